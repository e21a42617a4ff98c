"""Result files name the CPU by family, model and vector units, not by lscpu's name alone (two hosts
both named "AMD EPYC" were Zen 2 and Zen 5, and the speed differed with them)."""

from sph3d import provenance


def test_cpu_identity_from_cpuinfo(tmp_path):
    text = ("processor\t: 0\nvendor_id\t: AuthenticAMD\ncpu family\t: 23\nmodel\t\t: 49\n"
            "model name\t: AMD EPYC 7B12\nflags\t\t: fpu sse2 avx avx2 fma bmi2\n\n"
            "processor\t: 1\ncpu family\t: 23\nmodel\t\t: 49\nflags\t\t: fpu sse2 avx avx2 fma bmi2\n")
    (tmp_path / "cpuinfo").write_text(text)
    ident = provenance.cpu_identity(tmp_path / "cpuinfo")
    assert ident == {"family": 23, "model": 49, "vector": ["sse2", "avx", "avx2", "fma"]}
    (tmp_path / "c512").write_text(text.replace("avx2 fma", "avx2 fma avx512f avx512vl"))
    assert "avx512f" in provenance.cpu_identity(tmp_path / "c512")["vector"]


def test_machine_record_of_this_host():
    m = provenance.machine()
    assert isinstance(m["cpu_family"], int) and isinstance(m["cpu_model"], int)    # x86-64 Linux hosts
    assert "sse2" in m["cpu_vector"]
    assert {"cpu", "cores", "date"} <= set(m)
