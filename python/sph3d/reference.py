"""Analytic solutions for the channel cases.

Plane Poiseuille flow between no-slip walls at z = 0 and z = H driven by a body
force per unit mass F along x, kinematic viscosity nu:

  steady:   u(z) = F z (H - z) / (2 nu),  u_max = F H^2/(8 nu),  U_b = F H^2/(12 nu)
  start-up from rest (Morris, Fox, Zhu 1997, Eq. 22, their channel of width L = H):
            u(z,t) = F/(2 nu) z (H - z)
                     - sum_{n>=0} 4 F H^2/(nu pi^3 (2n+1)^3) sin(pi z (2n+1)/H)
                                   exp(-(2n+1)^2 pi^2 nu t / H^2)
"""

import numpy as np


def poiseuille_steady(z, H, F, nu):
    z = np.asarray(z, dtype=float)
    return F * z * (H - z) / (2.0 * nu)


def poiseuille_force(ub, H, nu):
    """Body force per unit mass that drives bulk velocity ub: 12 nu ub / H^2."""
    return 12.0 * nu * ub / H ** 2


def poiseuille_startup(z, t, H, F, nu, nterms=200):
    """Velocity at heights z and time t after a constant force F is switched on."""
    z = np.asarray(z, dtype=float)
    u = poiseuille_steady(z, H, F, nu)
    if t <= 0:
        return np.zeros_like(z)
    for n in range(nterms):
        k = 2 * n + 1
        term = 4.0 * F * H ** 2 / (nu * np.pi ** 3 * k ** 3) * np.sin(np.pi * z * k / H) \
            * np.exp(-k * k * np.pi ** 2 * nu * t / H ** 2)
        u = u - term
        if np.max(np.abs(term)) < 1e-16 * max(np.max(np.abs(u)), 1e-300):
            break
    return u


def viscous_time(H, nu):
    """(H/pi)^2/nu, the decay time of the slowest start-up mode."""
    return (H / np.pi) ** 2 / nu
