#!/usr/bin/env python3
"""The periodic hill's Eulerian reference, computed here: OpenFOAM (Debian's
``openfoam`` 1912, installed by this script when missing), simpleFoam,
laminar, 2-D (one cell across, empty faces), cyclic in x, the bulk velocity
held by meanVelocityForce, on the geometry of sph3d.geometry.hill_floor, at
Re = U_b H/nu = 50 on the crest bulk velocity (shared/data/hill/README.md).

    .venv/bin/python tools/hill_reference.py [--meshes 126x64 252x128] [--work out/hill_ref]
        [--out examples/hill/reference]

For each mesh NXxNZ it writes OUT/profiles_NXxNZ.csv (station x/H, height above
the local wall / H, u/U_b, z/H), and OUT/reference.json with the separation and
reattachment points on the lower wall (where the wall shear changes sign), the
residuals, the solver and version, the mesh and its run time, and the largest
difference between the meshes at the stations (in U_b).
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
from sph3d.cases.hill_fields import first_bubble
from sph3d.geometry import HILL_H, HILL_L, HILL_TOP, hill_floor

NU = 1.0e-6
UB = 1.785e-3                      # bulk velocity over the crest (2.035 H), Re = 50
STATIONS = (0.05, 0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0)
SPAN = 0.001                       # the one cell across (empty faces: 2-D)


def crest_to_mean():
    """The mean velocity over the fluid that holds U_b over the crest: the flow
    rate per width U_b (HILL_TOP - H) over the period's fluid area / L."""
    x = np.linspace(0.0, HILL_L, 200001)
    area = np.trapz(HILL_TOP - hill_floor(x), x)
    return UB * (HILL_TOP - HILL_H) / (area / HILL_L), area


def ensure_openfoam():
    if shutil.which("simpleFoam") and shutil.which("blockMesh"):
        return
    cmd = ["apt-get", "install", "-y", "openfoam"]
    if os.geteuid() != 0:
        cmd = ["sudo"] + cmd
    subprocess.run(cmd, check=True, env=dict(os.environ, DEBIAN_FRONTEND="noninteractive"))


def foam_env():
    """The environment of Debian's OpenFOAM (its etc/bashrc)."""
    out = subprocess.run(["bash", "-c", "source /usr/share/openfoam/etc/bashrc >/dev/null 2>&1; env -0"],
                         capture_output=True, check=True).stdout
    return dict(kv.split("=", 1) for kv in out.decode().split("\0") if "=" in kv)


HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    object      {obj};
}}
"""


def write(path, cls, obj, body):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(HEADER.format(cls=cls, obj=obj) + body)


def case(work, nx, nz, umean, iterations):
    top = HILL_TOP
    z0, zL = float(hill_floor(0.0)), float(hill_floor(HILL_L))
    xs = np.linspace(0.0, HILL_L, 801)[1:-1]
    curve = " ".join("(%.9g %s %.9g)" % (x, "{y}", z) for x, z in zip(xs, hill_floor(xs)))
    r = 20.0    # cells next to the walls 20 times thinner than those in the middle
    write(work / "system" / "blockMeshDict", "dictionary", "blockMeshDict", f"""
scale 1;
vertices
(
    (0 0 {z0}) ({HILL_L} 0 {zL}) ({HILL_L} {SPAN} {zL}) (0 {SPAN} {z0})
    (0 0 {top}) ({HILL_L} 0 {top}) ({HILL_L} {SPAN} {top}) (0 {SPAN} {top})
);
blocks
(
    hex (0 1 2 3 4 5 6 7) ({nx} 1 {nz}) simpleGrading (1 1 ((0.5 0.5 {r}) (0.5 0.5 {1 / r})))
);
edges
(
    polyLine 0 1 ({curve.replace("{y}", "0")})
    polyLine 3 2 ({curve.replace("{y}", repr(SPAN))})
);
boundary
(
    hill {{ type wall; faces ((0 3 2 1)); }}
    top {{ type wall; faces ((4 5 6 7)); }}
    left {{ type cyclic; neighbourPatch right; transform translational; separationVector ({HILL_L} 0 0);
           faces ((0 4 7 3)); }}
    right {{ type cyclic; neighbourPatch left; transform translational; separationVector ({-HILL_L} 0 0);
            faces ((1 2 6 5)); }}
    sides {{ type empty; faces ((0 1 5 4) (3 7 6 2)); }}
);
""")
    write(work / "system" / "controlDict", "dictionary", "controlDict", f"""
application     simpleFoam;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         {iterations};
deltaT          1;
writeControl    timeStep;
writeInterval   {iterations};
purgeWrite      1;
writeFormat     ascii;
writePrecision  10;
runTimeModifiable false;
""")
    write(work / "system" / "fvSchemes", "dictionary", "fvSchemes", """
ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) bounded Gauss linear; div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    write(work / "system" / "fvSolution", "dictionary", "fvSolution", """
solvers
{
    p { solver GAMG; smoother GaussSeidel; tolerance 1e-10; relTol 0.05; }
    U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-12; relTol 0.05; }
}
SIMPLE
{
    nNonOrthogonalCorrectors 1;
    consistent yes;
    pRefCell 0;
    pRefValue 0;
    residualControl { p 1e-8; U 1e-9; }
}
relaxationFactors { equations { U 0.9; } }
""")
    write(work / "system" / "fvOptions", "dictionary", "fvOptions", f"""
bulk
{{
    type            meanVelocityForce;
    selectionMode   all;
    fields          (U);
    Ubar            ({umean!r} 0 0);
}}
""")
    write(work / "constant" / "transportProperties", "dictionary", "transportProperties",
          f"transportModel Newtonian;\nnu {NU!r};\n")
    write(work / "constant" / "turbulenceProperties", "dictionary", "turbulenceProperties",
          "simulationType laminar;\n")
    write(work / "0" / "U", "volVectorField", "U", f"""
dimensions [0 1 -1 0 0 0 0];
internalField uniform ({umean!r} 0 0);
boundaryField
{{
    hill {{ type noSlip; }}
    top {{ type noSlip; }}
    left {{ type cyclic; }}
    right {{ type cyclic; }}
    sides {{ type empty; }}
}}
""")
    write(work / "0" / "p", "volScalarField", "p", """
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    hill { type zeroGradient; }
    top { type zeroGradient; }
    left { type cyclic; }
    right { type cyclic; }
    sides { type empty; }
}
""")


def read_vectors(path):
    text = Path(path).read_text()
    m = re.search(r"internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\(", text)
    n = int(m.group(1))
    body = text[m.end():]
    vals = np.array(re.findall(r"\(([^()]+)\)", body[:body.index("\n)")])[:n], dtype=str)
    return np.array([[float(v) for v in s.split()] for s in vals])


def run(cmd, cwd, env, log):
    with open(cwd / log, "w") as fh:
        p = subprocess.run(cmd, cwd=cwd, env=env, stdout=fh, stderr=subprocess.STDOUT)
    if p.returncode != 0:
        raise RuntimeError("%s failed in %s: %s" % (cmd[0], cwd, (cwd / log).read_text()[-2000:]))
    return (cwd / log).read_text()


def analyse(work, nx, nz):
    times = sorted((d for d in work.iterdir() if re.fullmatch(r"\d+", d.name) and d.name != "0"),
                   key=lambda d: int(d.name))
    last = times[-1]
    U = read_vectors(last / "U")
    C = read_vectors(last / "C")
    # one block of nx x 1 x nz cells, numbered by blockMesh with i (x) fastest, then k (z)
    Cs, Us = C.reshape(nz, nx, 3).transpose(1, 0, 2), U.reshape(nz, nx, 3).transpose(1, 0, 2)
    xcol = Cs[:, :, 0].mean(axis=1)
    profiles = []
    for s in STATIONS:
        x = s * HILL_H
        j = int(np.clip(np.searchsorted(xcol, x) - 1, 0, nx - 2))
        w = (x - xcol[j]) / (xcol[j + 1] - xcol[j])
        z = (1 - w) * Cs[j, :, 2] + w * Cs[j + 1, :, 2]
        u = (1 - w) * Us[j, :, 0] + w * Us[j + 1, :, 0]
        zw = float(hill_floor(x))
        for zz, uu in zip(z, u):
            profiles.append((s, (zz - zw) / HILL_H, uu / UB, zz / HILL_H))
    # wall shear sign on the lower wall: the first cell's velocity along the wall tangent
    xw = Cs[:, 0, 0]
    dz = np.gradient(hill_floor(xw), xw)
    t = np.c_[1.0 / np.sqrt(1 + dz ** 2), dz / np.sqrt(1 + dz ** 2)]
    ut = Us[:, 0, 0] * t[:, 0] + Us[:, 0, 2] * t[:, 1]
    sep, reat = first_bubble(xw, ut)
    # the same sign changes a distance d off the floor (along its normal, interpolated in each column):
    # what a probe at that height reads (SPH's near-floor fluid sits about a spacing up)
    ct = 1.0 / np.sqrt(1 + dz ** 2)
    utt = (Us[:, :, 0] + Us[:, :, 2] * dz[:, None]) * ct[:, None]
    dn = (Cs[:, :, 2] - hill_floor(xw)[:, None]) * ct[:, None]
    at_height = {}
    for d in np.arange(1, 41) * 0.25e-3:
        s_, r_ = first_bubble(xw, np.array([np.interp(d, dn[j], utt[j]) for j in range(nx)]))
        at_height["%.2f" % (d * 1e3)] = [None if s_ is None else s_ / HILL_H, None if r_ is None else r_ / HILL_H]
    # the crest's flow rate: U_b over 2.035 H
    crest = Us[0, :, 0]
    zc = Cs[0, :, 2]
    q = np.trapz(np.r_[0.0, crest, 0.0], np.r_[hill_floor(xcol[0]), zc, HILL_TOP])
    return {"profiles": np.array(profiles), "wall": np.c_[xw / HILL_H, ut / UB],
            "separation_xH": None if sep is None else sep / HILL_H,
            "reattachment_xH": None if reat is None else reat / HILL_H,
            "crest_bulk_over_Ub": q / (HILL_TOP - float(hill_floor(xcol[0]))) / UB, "iterations": int(last.name),
            "sign_changes_at_height_mm": at_height}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--meshes", nargs="+", default=["126x64", "252x128"])
    ap.add_argument("--iterations", type=int, default=6000)
    ap.add_argument("--work", default=str(ROOT / "out" / "hill_ref"))
    ap.add_argument("--out", default=str(ROOT / "examples" / "hill" / "reference"))
    ap.add_argument("--analyse-only", action="store_true", help="re-read the runs in --work, do not run")
    a = ap.parse_args()
    ensure_openfoam()
    env = foam_env()
    umean, area = crest_to_mean()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    res = {"solver": "OpenFOAM simpleFoam (laminar, SIMPLEC), Debian openfoam %s" % subprocess.run(
               ["dpkg-query", "-W", "-f", "${Version}", "openfoam"], capture_output=True, text=True).stdout,
           "case": "periodic hill, 2-D, cyclic in x, meanVelocityForce over all cells",
           "nu": NU, "Ub_crest": UB, "Re": UB * HILL_H / NU, "U_mean_held": umean, "fluid_area_m2": area,
           "date": time.strftime("%Y-%m-%d"), "meshes": {}}
    fields = {}
    for m in a.meshes:
        nx, nz = map(int, m.split("x"))
        work = Path(a.work) / m
        if not a.analyse_only:
            if work.exists():
                shutil.rmtree(work)
            case(work, nx, nz, umean, a.iterations)
            t0 = time.time()
            run(["blockMesh"], work, env, "log.blockMesh")
            run(["checkMesh"], work, env, "log.checkMesh")
            run(["simpleFoam"], work, env, "log.simpleFoam")
            (work / "wall_s").write_text("%.3f" % (time.time() - t0))
            run(["postProcess", "-func", "writeCellCentres", "-latestTime"], work, env, "log.centres")
        chk = (work / "log.checkMesh").read_text()
        log = (work / "log.simpleFoam").read_text()
        wall = float((work / "wall_s").read_text()) if (work / "wall_s").exists() else None
        r = analyse(work, nx, nz)
        np.savetxt(out / ("wall_%s.csv" % m), r.pop("wall"), delimiter=",", fmt="%.8g",
                   header="x_over_H,tangential_velocity_first_cell_over_Ub (OpenFOAM %s cells, lower wall)" % m)
        res_p = [float(x) for x in re.findall(r"Solving for p, Initial residual = ([0-9.eE+-]+)", log)[-1:]]
        res_u = [float(x) for x in re.findall(r"Solving for Ux, Initial residual = ([0-9.eE+-]+)", log)[-1:]]
        np.savetxt(out / ("profiles_%s.csv" % m), r.pop("profiles"), delimiter=",", fmt="%.8g",
                   header="x_over_H,height_above_wall_over_H,u_over_Ub,z_over_H (OpenFOAM %s cells)" % m)
        fields[m] = np.loadtxt(out / ("profiles_%s.csv" % m), delimiter=",")
        # meanVelocityForce's driving force per unit mass (the kinematic pressure gradient, m/s^2) at the end
        grad = [float(x) for x in re.findall(r"pressure gradient = ([0-9.eE+-]+)", log)[-1:]]
        r.update({"cells": nx * nz, "wall_s": wall, "final_residual_p": res_p[0] if res_p else None,
                  "pressure_gradient": grad[0] if grad else None,
                  "final_residual_Ux": res_u[0] if res_u else None, "converged": "SIMPLE solution converged" in log,
                  "max_non_orthogonality": float(re.search(r"Mesh non-orthogonality Max: ([0-9.]+)", chk).group(1))})
        res["meshes"][m] = r
        print(m, json.dumps(r), flush=True)
    if len(a.meshes) >= 2:
        c, f = fields[a.meshes[-2]], fields[a.meshes[-1]]
        diffs = {}
        for s in STATIONS:
            cc, ff = c[c[:, 0] == s], f[f[:, 0] == s]
            hh = np.linspace(max(cc[0, 1], ff[0, 1]), min(cc[-1, 1], ff[-1, 1]), 200)
            diffs[str(s)] = float(np.max(np.abs(np.interp(hh, cc[:, 1], cc[:, 2]) - np.interp(hh, ff[:, 1], ff[:, 2]))))
        res["mesh_difference_over_Ub"] = diffs
        res["mesh_difference_max_over_Ub"] = max(diffs.values())
        res["reference_mesh"] = a.meshes[-1]
        fine = res["meshes"][a.meshes[-1]]
        res["separation_xH"], res["reattachment_xH"] = fine["separation_xH"], fine["reattachment_xH"]
        res["pressure_gradient"] = fine["pressure_gradient"]
        res["sign_changes_at_height_mm"] = fine["sign_changes_at_height_mm"]
    (out / "reference.json").write_text(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
