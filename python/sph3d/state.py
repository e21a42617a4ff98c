"""Per-particle SPH state of a running instance as numpy arrays (owned particles)."""


def density(L):
    """rho of the particles owned by this rank (a view: writes go to LAMMPS)."""
    return L.numpy.extract_atom("rho")


def density_rate(L):
    """drho/dt of the particles owned by this rank, from the last force computation."""
    return L.numpy.extract_atom("drho")
