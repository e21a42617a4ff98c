"""An independent numpy statement of Eqs. (2), (7), (8) of the paper, pair by pair,
for checking pair_style sph3d on small configurations."""

import math

import numpy as np

SIGMA3 = 1.0 / (20.0 * math.pi)


def dw(q):
    """dw/dq of the M5 shape, piecewise (not the max() form of the C code)."""
    if q < 0.5:
        return -4 * (2.5 - q) ** 3 + 20 * (1.5 - q) ** 3 - 40 * (0.5 - q) ** 3
    if q < 1.5:
        return -4 * (2.5 - q) ** 3 + 20 * (1.5 - q) ** 3
    if q < 2.5:
        return -4 * (2.5 - q) ** 3
    return 0.0


def forces(x, v, rho, types, mass, fluid, rho0, c0, gamma, nu, h, K=20.0, eta=0.1, form="monaghan",
           alpha=0.0, delta=0.0, gravity=None, nopull=False):
    """Forces and density rates. Per-type arrays are indexed by type (1-based).
    alpha: Monaghan (1992) artificial viscosity; delta: Molteni-Colagrossi (2009)
    density diffusion between fluid particles; with ``gravity`` (a vector) the
    hydrostatic form (after Fourtakas et al. 2019): rho_a - rho_b less the
    hydrostatic difference (rho/c^2)_ab g.r_ab, (rho/c^2) averaged over a, b
    with c^2 = c0^2 (rho/rho0)^(gamma-1). nopull (wallpull no): the pressure
    term of a fluid-boundary pair with p_a + p_b floored at 0."""
    n = len(x)
    p = np.array([rho0[t] * c0[t] ** 2 / gamma[t] * ((rho[i] / rho0[t]) ** gamma[t] - 1.0)
                  for i, t in enumerate(types)])                        # Eq. (2)
    f = np.zeros((n, 3))
    drho = np.zeros(n)
    for a in range(n):
        for b in range(a + 1, n):
            ta, tb = types[a], types[b]
            if not fluid[ta] and not fluid[tb]:
                continue                                                 # boundary-boundary: none
            rab = x[a] - x[b]
            r = np.linalg.norm(rab)
            if r >= 2.5 * h:
                continue
            F = SIGMA3 * dw(r / h) / h ** 4 / r                           # grad_a w_ab = F r_ab
            uab = v[a] - v[b]
            ur = uab @ rab
            if fluid[ta] and fluid[tb]:
                nu_ab = 0.5 * (nu[ta] + nu[tb])
            else:
                nu_ab = nu[ta] if fluid[ta] else nu[tb]
            ma, mb = mass[ta], mass[tb]
            psum = p[a] + p[b]
            if nopull and fluid[ta] != fluid[tb]:
                psum = max(psum, 0.0)
            press = psum / (rho[a] * rho[b])
            cbar = 0.5 * (c0[ta] + c0[tb])
            if ur < 0:                                                   # approaching pairs only
                mu = h * ur / (r * r + (eta * h) ** 2)
                press += -alpha * cbar * mu / (0.5 * (rho[a] + rho[b]))  # Pi_ab
            if form == "monaghan":
                visc = K * nu_ab / (rho[a] + rho[b]) * ur / (r * r + (eta * h) ** 2)
                fa = -ma * mb * (press - visc) * F * rab                  # Eq. (8)
            else:
                fa = -ma * mb * press * F * rab + ma * mb * nu_ab * (rho[a] + rho[b]) / (rho[a] * rho[b]) \
                    * F * r * r / (r * r + (eta * h) ** 2) * uab          # Morris et al. 1997
            f[a] += fa
            f[b] -= fa
            drho[a] += mb * ur * F                                       # Eq. (7)
            drho[b] += ma * ur * F                                       # Eq. (7) / (13)
            if fluid[ta] and fluid[tb] and delta > 0:
                lap = 2 * F * r * r / (r * r + (eta * h) ** 2)           # Laplacian weight
                psi = rho[a] - rho[b]
                if gravity is not None:
                    k = [rho[i] / (c0[t] ** 2 * (rho[i] / rho0[t]) ** (gamma[t] - 1)) for i, t in ((a, ta), (b, tb))]
                    psi -= 0.5 * (k[0] + k[1]) * (np.asarray(gravity) @ rab)
                drho[a] += delta * h * cbar * psi * lap * mb / rho[b]
                drho[b] -= delta * h * cbar * psi * lap * ma / rho[a]
    return f, drho
