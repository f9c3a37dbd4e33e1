"""Mohr-Coulomb envelope from peak stresses: sigma1 = A + B sigma3 (compression positive).

With B = Kp = tan^2(45 + phi/2): sin(phi) = (B - 1) / (B + 1) and c = A / (2 sqrt(B)).
"""
import numpy as np


class MohrError(ValueError):
    """Too few or degenerate peak points for a fit."""


def fit_envelope(sigma3, sigma1):
    """Least-squares A, B of sigma1 = A + B sigma3 and the c, phi they imply."""
    sigma3, sigma1 = np.asarray(sigma3, float), np.asarray(sigma1, float)
    if sigma3.size < 2 or np.ptp(sigma3) <= 0:
        raise MohrError("a Mohr-Coulomb fit needs peaks at two confining pressures at least "
                        f"(got sigma3 = {sigma3.tolist()})")
    matrix = np.column_stack([np.ones_like(sigma3), sigma3])
    (a, b), *_ = np.linalg.lstsq(matrix, sigma1, rcond=None)
    if b <= 1:
        raise MohrError(f"slope B = {b:g} <= 1: the peaks do not strengthen with confinement")
    phi = np.arcsin((b - 1) / (b + 1))
    cohesion = a / (2 * np.sqrt(b))
    residual = sigma1 - (a + b * sigma3)
    return {"A": float(a), "B": float(b), "phi_deg": float(np.degrees(phi)),
            "c": float(cohesion), "residuals": residual.tolist()}


def circles(sigma3, sigma1):
    """(centre, radius) of each Mohr circle in the (sigma_n, tau) plane."""
    sigma3, sigma1 = np.asarray(sigma3, float), np.asarray(sigma1, float)
    return 0.5 * (sigma1 + sigma3), 0.5 * (sigma1 - sigma3)
