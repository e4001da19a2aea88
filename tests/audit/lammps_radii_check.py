#!/usr/bin/python3
"""Black-box check, on the installed LAMMPS, of the sliding rate the audit's LAMMPS models use
(docs/objectivity-audit.md): two touching spheres (diameter 1, overlap delta = 0.02) turn
rigidly about e3 at the rate W (fix move rotate: velocities and spins set, no sliding at all).
With the lever arms to the contact point vtr would be 0; LAMMPS's vtr = vt - (radi wi + radj wj)
x n gives -delta W x n, so after N steps the tangential force is kt N delta W dt (pair granular:
exactly, its rescale keeps the length; gran/hooke/history: a little less, its projection
shortens it). Early versions of pair_granular.cpp, which project and rescale only a history
leaning towards +n, would leave this one unprojected: kt delta W dt sin(N W dt/2)/sin(W dt/2).
Prints one line per case. Run with Debian's interpreter (python3-lammps):

    /usr/bin/python3 tests/audit/lammps_radii_check.py
"""
import math

from lammps import lammps

KT, DT, N, DELTA = 100.0, 0.001, 200, 0.02


def run(style, w):
    lmp = lammps(cmdargs=["-screen", "none", "-log", "none"])
    pair = {"granular": "pair_style granular\npair_coeff * * hooke 1000 0 tangential linear_history "
                        f"{KT} 0 1e6 damping velocity",
            "gran/hooke/history": f"pair_style gran/hooke/history 1000 {KT} 0 0 1000 0\npair_coeff * *"}[style]
    x = 0.5 - DELTA / 2
    script = f"""units lj
atom_style sphere
boundary f f f
region box block -5 5 -5 5 -5 5
create_box 1 box
create_atoms 1 single {-x} 0 0
create_atoms 1 single {x} 0 0
set group all diameter 1.0
set group all density 1.0
comm_modify vel yes
{pair}
fix 1 all move rotate 0 0 0 0 0 {1 if w > 0 else -1} {2 * math.pi / abs(w)}
timestep {DT}
compute f all pair/local p1 p2 p3 p4
run {N}"""
    for line in script.split("\n"):
        lmp.command(line)
    fs = lmp.numpy.extract_compute("f", 2, 2).ravel()[3]  # |fs| of the one pair
    lmp.close()
    return fs


if __name__ == "__main__":
    for style in ("granular", "gran/hooke/history"):
        for w in (1.0, -1.0, 3.0):
            fs = run(style, w)
            radii = KT * N * DELTA * abs(w) * DT
            phi = abs(w) * DT
            unprojected = KT * DELTA * phi * math.sin(N * phi / 2) / math.sin(phi / 2)
            print(f"{style:20s} W = {w:+.0f}: |fs| = {fs:.6f}; radii predict {radii:.6f} "
                  f"(unprojected {unprojected:.6f}), lever arms 0")
