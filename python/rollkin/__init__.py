"""rollkin: objective contact kinematics for DEM (Kuhn & Bagi), from Python.

Spheres and disks in bulk, over numpy arrays as a DEM code holds them::

    import numpy as np, rollkin
    r = rollkin.measures(x, v, omega, radius, contacts)           # N x 3 (N x 2), N, M x 2
    r.rolling_type3          # M x 3: Type 3 rolling (eq. 11) of every contact
    r.modes                  # M x 12 (2D: M x 6) mode coordinates, names in rollkin.MODE_NAMES[3]

Single contacts of any shape (the general path, curvature tensors)::

    c = rollkin.make_contact(x_p, x_q, x_c, n, K_p, K_q)
    m = rollkin.motion(du_p, du_q, dth_p, dth_q)
    y = rollkin.decompose(c, m)

Statistics and the paper-style table of the example driver::

    s = rollkin.statistics(x, v, omega, radius, contacts, strain_rate=0.05, label="peak")
    print(rollkin.table([s]))     # s.as_dict(): the rows by key

The objectivity checker on your own measure (a Python function of (contact, motion))::

    report = rollkin.objectivity_defect(my_measure, c, m)
    assert report, report.message()

Conventions: n points out of p into q; velocities in, rates out; increments in, increments out.
Bad input raises TypeError/ValueError naming the argument, or rollkin.StatusError (a ValueError)
with the rollkin::Status (``err.status``). YADE: rollkin.yade.
"""

import numpy as _np

from ._rollkin import (STATUS_DESCRIPTIONS, STATUS_NAMES, StatusError, __version__,
                       decompose, deformation, make_contact, motion, normal_deformation,
                       objectivity_defect, reference_point_defect, relative_rotation,
                       rigid_coordinates, rolling_type1_cross_n, rolling_type2_vector,
                       rolling_type3, sphere_contact, sphere_curvature, tangent_basis,
                       tangential_deformation, twist)
from . import _rollkin
from ._rollkin import Summary, statistics

StatusError.status = property(lambda self: self.args[1] if len(self.args) > 1 else None,
                              doc="the rollkin::Status name, e.g. 'non_finite_input'")
StatusError.__str__ = lambda self: str(self.args[0]) if self.args else ""

#: The names of the mode coordinates of decompose and Measures.modes, by dimension (theory §6):
#: normal and tangential deformation, rolling on the tangent basis, twist (3D), the rigid
#: translation dw_c and rotation dOmega of the pair (Option C: global axes); from the library
#: (rollkin::mode_names).
MODE_NAMES = _rollkin.MODE_NAMES

_FIELDS = ("normal", "basis", "modes", "deformation", "normal_deformation",
           "tangential_deformation", "relative_rotation", "rolling_type1_cross_n", "twist",
           "rolling_type3", "rolling_type2_vector", "contact_travel", "rigid_coordinates",
           "status")


class Measures:
    """Every measure of a batch of sphere (disk) contacts, one row per contact (rollkin.measures).

    Attributes (M contacts, D = 3 or 2; the positions' dtype):
      normal (M, D)                  n, the unit centre line out of p
      basis (M, 6) / (M, 2)          t1 then t2 (3D) of the tangent basis the modes use
      modes (M, 12) / (M, 6)         decompose's mode coordinates (names: MODE_NAMES[D])
      deformation (M, D)             du^def (eq. 1)
      normal_deformation (M,)        n . du^def
      tangential_deformation (M, D)  sliding P du^def
      relative_rotation (M, 3) / (M,)  dth^rel (eq. 2)
      rolling_type1_cross_n (M, D)   Type 1 rolling dth^rel x n (eq. 5)
      twist (M,)                     dth^rel . n (eq. 6), 3D only (None in 2D)
      rolling_type3 (M, D)           Type 3 rolling (eq. 11)
      rolling_type2_vector (M, D)    Type 2 rolling vector (eqs. 8-10)
      contact_travel (M, 2D)         [dr_p, dr_q]: the contact point's travel over p and q
      rigid_coordinates (M, D + R)   [dw_c, dOmega] (Option C, or B with rigid='branch')
      status (M,) int32              rollkin::Status codes (0: ok); status_names() as text
    On a failed status a contact's values are 0 (only with errors='status').
    """

    __slots__ = _FIELDS + ("dim",)

    def __init__(self, d, dim):
        for k in _FIELDS:
            setattr(self, k, d.get(k))
        self.dim = dim

    def __len__(self):
        return len(self.status)

    def status_names(self):
        """The status of every contact as its name ('ok', 'invalid_size', ...)."""
        return [STATUS_NAMES[s] for s in self.status]

    def as_dict(self):
        """The arrays by name (twist absent in 2D)."""
        return {k: getattr(self, k) for k in _FIELDS if getattr(self, k) is not None}

    def __repr__(self):
        bad = int(_np.count_nonzero(self.status))
        return f"<rollkin.Measures {len(self)} contacts, {self.dim}D, {bad} failed>"


def measures(positions, velocities, spins, radii, contacts, images=None, box=None,
             box_rate=None, rolling="type3", rigid="contact_mean", errors="raise"):
    """Every measure and the mode coordinates of sphere (disk) contacts -> Measures.

    positions, velocities  (N, 3) spheres or (N, 2) disks: centres and velocities (or increments)
    spins                  (N, 3); 2D: (N,), (N, 1) or (N, 3) with zero x, y (LAMMPS's omega)
    radii                  (N,)
    contacts               (M, 2) integer: particle ids (p, q); n points out of p into q
    images                 (M, D) integer, optional: q is taken at positions[q] + box @ images[k]
    box                    (D, D): the periodic cell, cell vectors as columns (YADE's
                           O.cell.hSize; LAMMPS: [[lx, xy, xz], [0, ly, yz], [0, 0, lz]])
    box_rate               (D, D), optional: d(box)/dt (or its increment); q's image then moves
                           at velocities[q] + box_rate @ images[k] (YADE: velGrad @ prevHSize)
    rolling, rigid         the coordinates of modes: 'type3' or 'type1'; 'contact_mean' (Option
                           C) or 'branch' (Option B)
    errors                 'raise' (default): a StatusError naming the first failed contact;
                           'status': return anyway, failed contacts 0 with their status set

    All float arrays share one dtype, float64 or float32 (the results have it), and must be
    C-contiguous: they are read in place, without a copy; anything else raises TypeError or
    ValueError (no silent conversion). contacts and images are copied to int64 (any integer
    dtype) and range-checked. The kernel runs with the GIL released. Velocities in, rates out;
    increments in, increments out. Each value is bitwise what the C++ batch (batch.hpp) and
    the per-contact spheres path give.
    """
    if errors not in ("raise", "status"):
        raise ValueError(f"errors: {errors!r}, expected 'raise' or 'status'")
    d = _rollkin.measures(positions, velocities, spins, radii, contacts, images, box, box_rate,
                          rolling, rigid)
    dim = positions.shape[1]
    result = Measures(d, dim)
    if errors == "raise":
        bad = _np.flatnonzero(result.status)
        if bad.size:
            k = int(bad[0])
            s = STATUS_NAMES[result.status[k]]
            pq = _np.asarray(contacts)[k]
            raise StatusError(
                f"measures: {bad.size} of {len(result)} contacts failed; the first, contact {k} "
                f"(particles {int(pq[0])}, {int(pq[1])}): {s} ({STATUS_DESCRIPTIONS[result.status[k]]}); "
                "errors='status' returns the per-contact status instead", s)
    return result


def table(summaries, out=None, title="rollkin", increments=False):
    """The paper-style table of rollkin.statistics summaries, side by side -> str.

    With out (a folder, created), also writes out/table.csv (17 significant digits) and
    out/table.md. The first row is the strain rate (increments=True: the increment dε) that
    normalises the rows below.
    """
    summaries = list(summaries)
    if len({s.dim for s in summaries}) > 1:  # checked before anything is written
        raise ValueError("table: the summaries mix 2D and 3D states")
    if out is not None:
        return _rollkin.table(summaries, str(out), title, increments)
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        return _rollkin.table(summaries, tmp, title, increments)


__all__ = ["measures", "Measures", "statistics", "Summary", "table", "MODE_NAMES", "STATUS_NAMES", "STATUS_DESCRIPTIONS",
           "StatusError", "decompose", "deformation", "make_contact", "motion",
           "normal_deformation", "objectivity_defect", "reference_point_defect",
           "relative_rotation", "rigid_coordinates", "rolling_type1_cross_n",
           "rolling_type2_vector", "rolling_type3", "sphere_contact", "sphere_curvature",
           "tangent_basis", "tangential_deformation", "twist", "__version__"]
