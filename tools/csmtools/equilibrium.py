"""The nodal force balance of a stored step, recomputed from fields.h5 alone.

An independent check of csm's acceptance test (macro/OutOfBalance.hpp), written from the
physics and not from the C++ code:

- internal forces f_int = sum over elements and 2x2 Gauss points of P grad_0 N w det J0, with
  F = I + grad_0 u from the step's nodal displacements and the Q8 serendipity shape functions
  (VTK_QUADRATIC_QUAD order), and P = J sigma F^-T from the stored Cauchy stress;
- the confining pressure as a follower load on the deformed lateral faces, integrated with
  3-point Gauss on each quadratic edge: f = -p int N n ds, n the outward normal;
- the Dirichlet dofs of the biaxial test: bottom and top u_y, and the bottom-centre node's u_x
  (smooth platens) or every bottom and top node's u_x (rough);
- R_free = f_int - f_pressure on the other dofs; f_boundary = f_pressure there and f_int on the
  Dirichlet dofs; the residual ratio is |R_free| / |f_boundary| (2-norms).
"""
import numpy as np

from .fields import FieldsError

# Natural coordinates of the Q8 nodes (corners counterclockwise from (-1, -1), then mid-sides
# 0-1, 1-2, 2-3, 3-0) and of the 2x2 Gauss points, gp k = 0..3 counterclockwise from (-, -).
NODE_XI = np.array([-1.0, 1.0, 1.0, -1.0, 0.0, 1.0, 0.0, -1.0])
NODE_ETA = np.array([-1.0, -1.0, 1.0, 1.0, -1.0, 0.0, 1.0, 0.0])
GAUSS = np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]) / np.sqrt(3.0)
EDGE_POINTS = np.array([-np.sqrt(0.6), 0.0, np.sqrt(0.6)])
EDGE_WEIGHTS = np.array([5.0, 8.0, 5.0]) / 9.0


def shape_gradients(xi, eta):
    """(8, 2) derivatives dN_a/d(xi, eta) of the Q8 serendipity functions at (xi, eta)."""
    xa, ea = NODE_XI, NODE_ETA
    grad = np.zeros((8, 2))
    c = slice(0, 4)
    grad[c, 0] = 0.25 * xa[c] * (1 + eta * ea[c]) * (2 * xi * xa[c] + eta * ea[c])
    grad[c, 1] = 0.25 * ea[c] * (1 + xi * xa[c]) * (xi * xa[c] + 2 * eta * ea[c])
    for a in range(4, 8):
        if xa[a] == 0.0:  # mid-sides of the bottom and top edges: (1 - xi^2)(1 + eta eta_a)/2
            grad[a] = [-xi * (1 + eta * ea[a]), 0.5 * (1 - xi * xi) * ea[a]]
        else:             # of the right and left edges: (1 + xi xi_a)(1 - eta^2)/2
            grad[a] = [0.5 * xa[a] * (1 - eta * eta), -eta * (1 + xi * xa[a])]
    return grad


def internal_forces(nodes, elements, displacement, cauchy):
    """f_int (n_nodes, 2) and F (n_gp, 2, 2) from the displacements and the gps' Cauchy stress
    (n_gp x 4 as 11, 12, 21, 22; gp id = 4 element + k)."""
    f = np.zeros_like(nodes)
    F_all = np.zeros((4 * len(elements), 2, 2))
    for e, element in enumerate(elements):
        X, u = nodes[element], displacement[element]
        for k, (xi, eta) in enumerate(GAUSS):
            dN = shape_gradients(xi, eta)
            J0 = X.T @ dN                       # dX/d(xi, eta)
            grad0 = dN @ np.linalg.inv(J0)      # dN_a/dX_J
            F = np.eye(2) + u.T @ grad0         # F_iJ = delta_iJ + u_ia dN_a/dX_J
            sigma = cauchy[4 * e + k].reshape(2, 2)
            P = np.linalg.det(F) * sigma @ np.linalg.inv(F).T
            f[element] += grad0 @ P.T * np.linalg.det(J0)
            F_all[4 * e + k] = F
    return f, F_all


def face_nodes(nodes):
    """Node ids of the bottom, top (sorted by x), left and right faces (sorted by y)."""
    x, y = nodes[:, 0], nodes[:, 1]
    tol = 1e-9 * max(np.ptp(x), np.ptp(y))

    def on(mask, key):
        ids = np.flatnonzero(mask)
        return ids[np.argsort(key[ids])]
    return (on(np.abs(y - y.min()) < tol, x), on(np.abs(y - y.max()) < tol, x),
            on(np.abs(x - x.min()) < tol, y), on(np.abs(x - x.max()) < tol, y))


def pressure_forces(nodes, displacement, pressure):
    """Nodal forces (n_nodes, 2) of a pressure on the deformed lateral faces, each face cut
    into quadratic edges of three consecutive nodes, the material on the edge's left."""
    f = np.zeros_like(nodes)
    current = nodes + displacement
    _, _, left, right = face_nodes(nodes)
    # Counterclockwise around the specimen: up the right face, down the left one.
    for face in (right, left[::-1]):
        for start in range(0, len(face) - 2, 2):
            edge = face[start:start + 3]
            x = current[edge]
            for s, w in zip(EDGE_POINTS, EDGE_WEIGHTS):
                N = np.array([0.5 * s * (s - 1), 1 - s * s, 0.5 * s * (s + 1)])
                tangent = np.array([s - 0.5, -2 * s, s + 0.5]) @ x
                normal = np.array([tangent[1], -tangent[0]])  # outward, times ds/d(s)
                f[edge] -= pressure * w * np.outer(N, normal)
    return f


def dirichlet_dofs(nodes, platen):
    """Dofs (2 node + component) with a prescribed displacement in the biaxial test."""
    bottom, top, _, _ = face_nodes(nodes)
    dofs = [2 * n + 1 for n in bottom] + [2 * n + 1 for n in top]
    if platen == "rough":
        dofs += [2 * n for n in bottom] + [2 * n for n in top]
    elif platen == "smooth":
        dofs.append(2 * bottom[len(bottom) // 2])
    else:
        raise FieldsError(f"unknown platen '{platen}' in /loading (expected smooth | rough)")
    return np.array(sorted(dofs))


def balance(nodes, elements, displacement, cauchy, pressure, platen):
    """|R_free|, |f_boundary| and the largest |F - F_stored| input check of one step."""
    f_int, F = internal_forces(nodes, elements, displacement, cauchy)
    f_p = pressure_forces(nodes, displacement, pressure).ravel()
    f_int = f_int.ravel()
    fixed = dirichlet_dofs(nodes, platen)
    free = np.ones(f_int.size, dtype=bool)
    free[fixed] = False
    boundary = np.where(free, f_p, f_int)
    residual = np.where(free, f_int - f_p, 0.0)
    return float(np.linalg.norm(residual)), float(np.linalg.norm(boundary)), F


def ratio(free_norm, boundary_norm):
    """|R_free| / |f_boundary|, as curve.csv defines it (0 without any force)."""
    if boundary_norm > 0.0:
        return free_norm / boundary_norm
    return float("inf") if free_norm > 0.0 else 0.0
