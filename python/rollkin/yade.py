"""rollkin.yade: the measures of every sphere-sphere contact of a running YADE simulation.

Call it from a PyRunner placed between InteractionLoop and NewtonIntegrator, so that positions,
velocities and the interactions are of the same step::

    import rollkin.yade
    def measure():
        r, ids = rollkin.yade.measures(O)
        ...                       # r.rolling_type3, r.twist, r.modes: one row per interaction
    O.engines = [ForceResetter(), InsertionSortCollider(...), InteractionLoop(...),
                 PyRunner(command='measure()', iterPeriod=100), NewtonIntegrator(...)]

YADE's conventions, as rollkin.yade reads them:
  * p is id1 and q is id2 (YADE's i.geom.normal points from id1 to id2, as rollkin's n from p to q);
  * q is taken at b2.state.pos + O.cell.hSize @ i.cellDist (positions unwrapped, as YADE keeps
    them; a script that wraps positions without updating cellDist is refused: the image
    distance is then far from r1 + r2);
  * with the default O.cell.homoDeform = 2, b.state.vel is the whole velocity (it includes
    velGrad @ pos) and q's image moves at velGrad @ prevHSize @ cellDist in addition; the other
    homoDeform modes are refused while the cell deforms;
  * velocities in, rates out (YADE's velocities are half a step behind the positions).
Only interactions between two bodies with a Sphere shape are measured (others are counted in
``skipped``).
"""

import numpy as np

import rollkin


def _matrix(m):
    return np.array([[m[r, c] for c in range(3)] for r in range(3)], dtype=np.float64)


class YadeArrays:
    """What rollkin.yade reads from O: the arrays of rollkin.measures and the YADE ids.

    positions, velocities, spins (N, 3), radii (N,), body_ids (N,) of the sphere bodies;
    contacts (M, 2) indices into them (id1 -> p, id2 -> q), interaction_ids (M, 2) YADE's
    (id1, id2), images (M, 3) i.cellDist, box O.cell.hSize and box_rate velGrad @ prevHSize (None
    when O is not periodic), skipped: real interactions not between two spheres.
    """

    def __init__(self, O):
        bodies = [b for b in O.bodies if b is not None and b.shape is not None
                  and type(b.shape).__name__ == "Sphere"]
        self.body_ids = np.array([b.id for b in bodies], dtype=np.int64)
        self.positions = np.array([tuple(b.state.pos) for b in bodies], dtype=np.float64).reshape(-1, 3)
        self.velocities = np.array([tuple(b.state.vel) for b in bodies], dtype=np.float64).reshape(-1, 3)
        self.spins = np.array([tuple(b.state.angVel) for b in bodies], dtype=np.float64).reshape(-1, 3)
        self.radii = np.array([b.shape.radius for b in bodies], dtype=np.float64)
        index = {int(i): k for k, i in enumerate(self.body_ids)}
        contacts, ids, images, self.skipped = [], [], [], 0
        for i in O.interactions:
            if not i.isReal:
                continue
            if i.id1 not in index or i.id2 not in index:
                self.skipped += 1
                continue
            contacts.append((index[i.id1], index[i.id2]))
            ids.append((i.id1, i.id2))
            images.append(tuple(i.cellDist))
        self.contacts = np.array(contacts, dtype=np.int64).reshape(-1, 2)
        self.interaction_ids = np.array(ids, dtype=np.int64).reshape(-1, 2)
        self.images = self.box = self.box_rate = None
        if O.periodic:
            cell = O.cell
            velgrad = _matrix(cell.velGrad)
            if cell.homoDeform != 2 and np.any(velgrad != 0):
                raise ValueError(f"O.cell.homoDeform = {cell.homoDeform}: rollkin.yade reads the default "
                                 "homoDeform = 2 (b.state.vel includes velGrad @ pos) while the cell deforms")
            self.images = np.array(images, dtype=np.int64).reshape(-1, 3)
            self.box = _matrix(cell.hSize)
            self.box_rate = velgrad @ _matrix(cell.prevHSize)
        self._check_images()

    def _check_images(self):
        """Every real interaction must touch (to within half the radii sum) through its image."""
        if len(self.contacts) == 0:
            return
        p, q = self.contacts[:, 0], self.contacts[:, 1]
        xq = self.positions[q]
        if self.images is not None:
            xq = xq + self.images @ self.box.T
        ell = np.linalg.norm(xq - self.positions[p], axis=1)
        rsum = self.radii[p] + self.radii[q]
        bad = np.flatnonzero(np.abs(ell - rsum) > 0.5 * rsum)
        if bad.size:
            k = int(bad[0])
            raise ValueError(
                f"{bad.size} interactions do not touch through their image: the first, "
                f"({self.interaction_ids[k, 0]}, {self.interaction_ids[k, 1]}), has centre distance "
                f"{ell[k]:.6g} for radii sum {rsum[k]:.6g} (positions wrapped without cellDist?)")


def measures(O=None, errors="raise", **options):
    """The measures of every real sphere-sphere interaction of O -> (rollkin.Measures, ids).

    ids (M, 2): YADE's (id1, id2) of each row. options go to rollkin.measures (rolling=, rigid=).
    Raises ValueError for an inconsistent image or homoDeform, StatusError for a failed contact.
    """
    if O is None:
        from yade.wrapper import Omega
        O = Omega()
    a = YadeArrays(O)
    res = rollkin.measures(a.positions, a.velocities, a.spins, a.radii, a.contacts, images=a.images,
                           box=a.box, box_rate=a.box_rate, errors=errors, **options)
    return res, a.interaction_ids


def statistics(O=None, strain_rate=1.0, label="yade", **options):
    """The statistics of rollkin-analyze and the example driver over O's sphere contacts ->
    rollkin.Summary (print several with rollkin.table). strain_rate normalises the rates
    (Types 2, 3 by D-bar * strain_rate, twist and Type 1 by strain_rate); options:
    mean_diameter."""
    if O is None:
        from yade.wrapper import Omega
        O = Omega()
    a = YadeArrays(O)
    return rollkin.statistics(a.positions, a.velocities, a.spins, a.radii, a.contacts, images=a.images,
                              box=a.box, box_rate=a.box_rate, strain_rate=strain_rate, label=label, **options)
