"""LAMMPS data files of atom_style sph3d (columns: id type rho x y z), the one
writer and reader of the package: sph3d.geometry's channel and hill scenes and
sph3d.scene's TOML scenes are written by :func:`write`; tools read them back
with :func:`read`."""

from pathlib import Path

import numpy as np


def write(path, box, masses, types, rho, x, comment, digits=12):
    """Write a data file: box ((xlo, xhi), (ylo, yhi), (zlo, zhi)), masses {type: m}
    (every type 1..max), per particle types, densities rho and positions x (n x 3),
    ids 1..n in that order; numbers to ``digits`` significant digits; comment: the
    header line's text."""
    t = np.asarray(types, dtype=int)
    r = np.asarray(rho, dtype=float)
    x = np.asarray(x, dtype=float)
    if not (len(t) == len(r) == len(x)):
        raise ValueError("sph3d.data.write: %d types, %d densities, %d positions" % (len(t), len(r), len(x)))
    ntypes = max(masses)
    if sorted(masses) != list(range(1, ntypes + 1)) or (len(t) and (t.min() < 1 or t.max() > ntypes)):
        raise ValueError("sph3d.data.write: masses for types %s, particles of types %d..%d"
                         % (sorted(masses), t.min(), t.max()))
    g = "%%.%dg" % digits
    (xlo, xhi), (ylo, yhi), (zlo, zhi) = box
    lines = ["# " + comment, "", "%d atoms" % len(t), "%d atom types" % ntypes, "",
             (g + " " + g + " xlo xhi") % (xlo, xhi), (g + " " + g + " ylo yhi") % (ylo, yhi),
             (g + " " + g + " zlo zhi") % (zlo, zhi), "", "Masses", ""]
    lines += [("%d " + g) % (k, masses[k]) for k in range(1, ntypes + 1)]
    lines += ["", "Atoms # sph3d", ""]
    row = "%d %d " + " ".join([g] * 4)
    body = "\n".join(row % (i + 1, t[i], r[i], x[i, 0], x[i, 1], x[i, 2]) for i in range(len(t)))
    Path(path).write_text("\n".join(lines) + "\n" + body + "\n")


def read(path):
    """A data file of atom_style sph3d: {"box": (3, 2) array, "masses": {type: m},
    "id", "type" (int arrays), "rho" (array), "x" (n x 3)}, in the file's order.
    Sections other than Masses and Atoms (Velocities) are skipped."""
    box, masses, atoms, sec = [], {}, [], None
    for line in Path(path).read_text().splitlines():
        w = line.split("#")[0].split()
        if not w:
            continue
        if len(w) == 4 and w[2] in ("xlo", "ylo", "zlo"):
            box.append((float(w[0]), float(w[1])))
        elif w[0] in ("Masses", "Atoms", "Velocities") and len(w) == 1:
            sec = w[0]
        elif sec == "Masses":
            masses[int(w[0])] = float(w[1])
        elif sec == "Atoms":
            atoms.append([float(v) for v in w[:6]])
    a = np.array(atoms, dtype=float).reshape(-1, 6)
    return {"box": np.array(box), "masses": masses, "id": a[:, 0].astype(int), "type": a[:, 1].astype(int),
            "rho": a[:, 2], "x": a[:, 3:6]}
