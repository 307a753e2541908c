#!/usr/bin/env python3
"""Independent numpy/scipy reference of the MMG standard method for the KVLCC2 7 m model.

Purpose
-------
A second, independent implementation of the MMG standard method of Yasukawa & Yoshimura (2015), in
the frames and signs of docs/model.md and as docs/mmg.md describes shipfit's, used to

  * time scipy's RK45 (Dormand-Prince 5(4), ``solve_ivp(method="RK45")``) on a 120 s, 35 deg
    starboard turn, as a baseline for shipfit's C++ integrators;
  * compute turning-circle characteristics on both sides and set them beside the SIMMAN 2008
    free-running results quoted in docs/mmg.md;
  * dump a 1 s-sampled trajectory in shipfit's run-file columns so that the C++ MMG model can be
    cross-checked against this one sample by sample.

Requirements: Python 3 with numpy and scipy. On Debian: ``apt-get install python3-scipy
python3-numpy`` and run with ``/usr/bin/python3 bench/kvlcc2_scipy.py`` (the pyenv python3 on PATH
in the development container has no scipy).

Model (docs/mmg.md; parameters from the tables of Yasukawa & Yoshimura 2015, J. Mar. Sci.
Technol. 20:37-52, as in coefficients/kvlcc2.xml)
--------------------------------------------------------------------------------------------
Body frame x forward, y starboard, origin at midship; earth frame x north, y east; psi from north
towards east. delta > 0 is rudder to starboard and turns the ship to starboard.
States: [u, v_m, r, x, y, psi, delta] (m/s, m/s, rad/s, m, m, rad, rad).
Hull forces are non-dimensionalised with 1/2 rho L d U^2 (moment 1/2 rho L^2 d U^2),
v' = v_m/U, r' = r L/U, U = sqrt(u^2 + v_m^2), beta = atan2(-v_m, u).

Propeller:  X_P = (1 - t_P) rho n^2 D_P^4 K_T,  K_T = k0 + k1 J_P + k2 J_P^2,
            J_P = u (1 - w_P) / (n D_P),  beta_P = beta - x_P' r',
            1 - w_P = (1 - w_P0) [1 + (1 - exp(-C1 |beta_P|)) (C2 - 1)],
            C2 = C2+ if beta_P > 0 else C2-.
Rudder:     u_R = epsilon u (1 - w_P) sqrt(eta {1 + kappa (sqrt(1 + 8 K_T / (pi J_P^2)) - 1)}^2
                                            + (1 - eta)),  eta = D_P / H_R,
            v_R = U gamma_R beta_R,  beta_R = beta - l_R' r',
            gamma_R = gamma_R- if beta_R < 0 else gamma_R+,
            alpha_R = delta - atan2(v_R, u_R),  U_R^2 = u_R^2 + v_R^2,
            F_N = 1/2 rho A_R U_R^2 f_alpha sin(alpha_R),
            X_R = -(1 - t_R) F_N sin(delta), Y_R = -(1 + a_H) F_N cos(delta),
            N_R = -(x_R + a_H x_H) F_N cos(delta)   (x_R = x_R' L, x_H = x_H' L).
The u_R expression needs J_P > 0 (u > 0, n > 0); it is not guarded, as u stays well above zero
in the manoeuvres simulated here.

Rudder actuator: no servo lag. The command is clipped to +-35 deg and the rudder moves at the
rate limit (15.68 deg/s) towards it until it gets there, then stays. The direction of motion is
fixed when the command is given, so the small overshoot of the delta state at arrival (about
0.003 deg here: both solutions of the embedded pair overshoot alike, so the error estimate does
not see it) does not make the rudder chatter; the forces and the dump use the state saturated at
the command. The right-hand side is therefore non-smooth at
t = 35/15.68 = 2.232 s; RK45 handles the kink by rejecting and shrinking steps. That is acceptable
for a timing comparison (shipfit's integrators see the same kink unless told to stop at it) but
costs a few extra RHS evaluations and limits the local accuracy right at the kink.

Integration: solve_ivp(method="RK45", rtol=1e-6, atol=ATOL) with the absolute tolerance scaled
like the states: ATOL = 1e-6 * [U0, U0, U0/L, L, L, 1 rad, 0.1 rad].

Propeller revolutions: "self-propelled", the n > 0 with X_H + X_R + X_P = 0 in straight motion at
U0 with delta = 0 (found with scipy.optimize.brentq), held constant during the manoeuvre.

Usage
-----
  kvlcc2_scipy.py [--repeat N] [--characteristics] [--dump FILE.csv]

Prints the self-propulsion n, then ``scipy_rk45_us_per_run: <median wall time per 120 s run in
microseconds>`` and the RHS evaluation count of one run; optionally the turning characteristics
of the 35 deg turn to both sides, and the 120 s starboard turn sampled every 1 s as CSV.
"""

import argparse
import math
import statistics
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

# --------------------------------------------------------------------------------------------
# Parameters: KVLCC2 7 m model (values from Yasukawa & Yoshimura 2015, as coefficients/kvlcc2.xml).
# --------------------------------------------------------------------------------------------
RHO = 1025.0          # water density [kg/m^3]
L = 7.00              # length between perpendiculars [m]
B = 1.27              # breadth [m] (not used by the equations, kept for completeness)
D = 0.46              # draught d [m]
VOLUME = 3.27         # displacement volume [m^3]
X_G = 0.25            # centre of gravity from midship, + forward [m]
K_ZZ = 0.25 * L       # yaw radius of gyration [m]
D_P = 0.216           # propeller diameter [m]
H_R = 0.345           # rudder span [m]
A_R = 0.0539          # rudder area [m^2]
U0 = 1.179            # approach speed [m/s] (SIMMAN 2008 free-running tests, Fn 0.142)
RUDDER_RATE = math.radians(15.68)   # rudder rate limit at model scale [rad/s]
RUDDER_MAX = math.radians(35.0)     # rudder angle limit [rad]

# Non-dimensional masses (by 1/2 rho L^2 d) and added yaw inertia (by 1/2 rho L^4 d).
M_X_DASH, M_Y_DASH, J_Z_DASH = 0.022, 0.223, 0.011

# Hull coefficients (force by 1/2 rho L d U^2, moment by 1/2 rho L^2 d U^2, midship origin).
R_0 = 0.022
X_VV, X_VR, X_RR, X_VVVV = -0.040, 0.002, 0.011, 0.771
Y_V, Y_R, Y_VVV, Y_VVR, Y_VRR, Y_RRR = -0.315, 0.083, -1.607, 0.379, -0.391, 0.008
N_V, N_R, N_VVV, N_VVR, N_VRR, N_RRR = -0.137, -0.049, -0.030, -0.294, 0.055, -0.013

# Propeller and wake.
T_P = 0.220                          # thrust deduction
W_P0 = 0.40                          # wake fraction in straight motion
K0, K1, K2 = 0.2931, -0.2753, -0.1385
X_P_DASH = -0.48                     # propeller position / L
C1, C2_POS, C2_NEG = 2.0, 1.6, 1.1   # wake model constants (C2 for beta_P > 0 / <= 0)

# Rudder.
T_R = 0.387                          # steering resistance deduction
A_H = 0.312                          # rudder force increase factor
X_H_DASH = -0.464                    # position of the additional lateral force / L
X_R_DASH = -0.500                    # rudder position / L
GAMMA_R_NEG, GAMMA_R_POS = 0.395, 0.640   # flow straightening for beta_R < 0 / >= 0
L_R_DASH = -0.710                    # effective rudder position / L
EPSILON = 1.09                       # (1 - w_R) / (1 - w_P)
KAPPA = 0.50
F_ALPHA = 2.747                      # rudder normal-force gradient [1/rad]
ETA = D_P / H_R

# Derived dimensional quantities.
MASS = RHO * VOLUME
HALF_RHO_L2D = 0.5 * RHO * L * L * D
M_X = M_X_DASH * HALF_RHO_L2D
M_Y = M_Y_DASH * HALF_RHO_L2D
J_Z = J_Z_DASH * 0.5 * RHO * L ** 4 * D
I_ZG = MASS * K_ZZ ** 2
X_R_DIM = X_R_DASH * L
X_H_DIM = X_H_DASH * L

# Mass matrix of the midship-origin equations of motion (docs/mmg.md):
#   [m+m_x   0         0                    ] [du/dt ]
#   [0       m+m_y     x_G m                ] [dv/dt ]
#   [0       x_G m     I_zG + x_G^2 m + J_z ] [dr/dt ]
M11 = MASS + M_X
M22 = MASS + M_Y
M23 = X_G * MASS
M33 = I_ZG + X_G ** 2 * MASS + J_Z
DET_SWAY_YAW = M22 * M33 - M23 * M23

# Absolute tolerances, scaled like the states [u, v, r, x, y, psi, delta].
ATOL = 1e-6 * np.array([U0, U0, U0 / L, L, L, 1.0, 0.1])
RTOL = 1e-6

# SIMMAN 2008 (MARIN) free-running 35 deg turns, as quoted in docs/mmg.md: advance, transfer,
# tactical diameter in L (the transfer values are approximate).
SIMMAN = {"starboard": (3.02, 1.20, 3.07), "port": (3.09, 1.35, 3.33)}


# --------------------------------------------------------------------------------------------
# Forces
# --------------------------------------------------------------------------------------------
def forces(u, v, r, delta, n):
    """Return the total external force (X, Y, N) [N, N, N m] on the ship (hull + propeller + rudder)."""
    U = math.sqrt(u * u + v * v)
    beta = math.atan2(-v, u)
    vp = v / U
    rp = r * L / U

    # Hull (non-dimensional polynomials, then dimensional).
    x_h = -R_0 + X_VV * vp * vp + X_VR * vp * rp + X_RR * rp * rp + X_VVVV * vp ** 4
    y_h = (Y_V * vp + Y_R * rp + Y_VVV * vp ** 3 + Y_VVR * vp * vp * rp
           + Y_VRR * vp * rp * rp + Y_RRR * rp ** 3)
    n_h = (N_V * vp + N_R * rp + N_VVV * vp ** 3 + N_VVR * vp * vp * rp
           + N_VRR * vp * rp * rp + N_RRR * rp ** 3)
    q = 0.5 * RHO * L * D * U * U
    X_H, Y_H, N_H = q * x_h, q * y_h, q * L * n_h

    # Propeller: Yasukawa's wake model with C1, C2+/C2-.
    beta_p = beta - X_P_DASH * rp
    c2 = C2_POS if beta_p > 0.0 else C2_NEG
    one_minus_wp = (1.0 - W_P0) * (1.0 + (1.0 - math.exp(-C1 * abs(beta_p))) * (c2 - 1.0))
    j_p = u * one_minus_wp / (n * D_P)
    k_t = K0 + K1 * j_p + K2 * j_p * j_p
    X_P = (1.0 - T_P) * RHO * n * n * D_P ** 4 * k_t

    # Rudder inflow: longitudinal part accelerated by the propeller slipstream.
    slip = 1.0 + KAPPA * (math.sqrt(1.0 + 8.0 * k_t / (math.pi * j_p * j_p)) - 1.0)
    u_r = EPSILON * u * one_minus_wp * math.sqrt(ETA * slip * slip + (1.0 - ETA))
    # Lateral part straightened by the hull.
    beta_r = beta - L_R_DASH * rp
    gamma_r = GAMMA_R_NEG if beta_r < 0.0 else GAMMA_R_POS
    v_r = U * gamma_r * beta_r
    alpha_r = delta - math.atan2(v_r, u_r)
    f_n = 0.5 * RHO * A_R * (u_r * u_r + v_r * v_r) * F_ALPHA * math.sin(alpha_r)
    cd, sd = math.cos(delta), math.sin(delta)
    X_Rd = -(1.0 - T_R) * f_n * sd
    Y_Rd = -(1.0 + A_H) * f_n * cd
    N_Rd = -(X_R_DIM + A_H * X_H_DIM) * f_n * cd

    return X_H + X_Rd + X_P, Y_H + Y_Rd, N_H + N_Rd


def self_propulsion_revs():
    """n [rps] with X = X_H + X_R + X_P = 0 at u = U0, v = r = 0, delta = 0."""
    return brentq(lambda n: forces(U0, 0.0, 0.0, 0.0, n)[0], 1.0, 50.0, xtol=1e-12, rtol=1e-14)


def make_rhs(n, delta_command, delta_start=0.0):
    """Right-hand side for constant revolutions n and a rudder command given at t = 0."""
    delta_c = min(max(delta_command, -RUDDER_MAX), RUDDER_MAX)
    # Direction of rudder motion, fixed at the command: the rudder runs at the rate limit until
    # it has reached the command and then stays there (no chatter after a tiny overshoot).
    direction = math.copysign(1.0, delta_c - delta_start) if delta_c != delta_start else 0.0
    lo, hi = min(delta_start, delta_c), max(delta_start, delta_c)

    def rhs(t, s):
        u, v, r, _x, _y, psi, delta = s
        # The step that crosses the arrival overshoots the delta state slightly (both solutions
        # of the embedded pair overshoot alike, so the error estimate does not see it); the
        # rudder the ship feels is the state saturated at the command.
        X, Y, N = forces(u, v, r, min(max(delta, lo), hi), n)
        # Right-hand sides of the equations of motion with the rigid-body terms moved across.
        fx = X + M22 * v * r + X_G * MASS * r * r
        fy = Y - M11 * u * r
        fn = N - X_G * MASS * u * r
        du = fx / M11
        dv = (M33 * fy - M23 * fn) / DET_SWAY_YAW
        dr = (M22 * fn - M23 * fy) / DET_SWAY_YAW
        cp, sp = math.cos(psi), math.sin(psi)
        ddelta = direction * RUDDER_RATE if direction * (delta_c - delta) > 0.0 else 0.0
        return [du, dv, dr, u * cp - v * sp, u * sp + v * cp, r, ddelta]

    return rhs


def approach_state():
    return np.array([U0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])


def simulate(rhs, t_end, **kwargs):
    return solve_ivp(rhs, (0.0, t_end), approach_state(), method="RK45",
                     rtol=RTOL, atol=ATOL, **kwargs)


# --------------------------------------------------------------------------------------------
# Tasks
# --------------------------------------------------------------------------------------------
def time_runs(rhs, repeat, t_end=120.0):
    """Median wall time [us] of `repeat` runs of the 120 s turn, and the RHS count of one run."""
    sol = simulate(rhs, t_end)          # warm-up (imports, caches) and correctness check
    if not sol.success:
        sys.exit("integration failed: " + sol.message)
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        simulate(rhs, t_end)
        times.append(time.perf_counter() - t0)
    return statistics.median(times) * 1e6, sol.nfev, sol.t.size - 1


def heading_event(angle_deg, side, terminal=False):
    """Event: heading change (side * psi) crosses angle_deg, increasing."""
    target = math.radians(angle_deg)

    def event(t, s):
        return side * s[5] - target

    event.terminal = terminal
    event.direction = 1.0
    return event


def turning_characteristics(n, side, t_max=600.0):
    """35 deg turn to `side` (+1 starboard, -1 port) until 360 deg of heading change."""
    rhs = make_rhs(n, side * RUDDER_MAX)
    events = [heading_event(90.0, side), heading_event(180.0, side),
              heading_event(360.0, side, terminal=True)]
    sol = simulate(rhs, t_max, events=events)
    if sol.status != 1 or any(len(e) == 0 for e in sol.y_events):
        sys.exit("turn to side %+d did not reach 360 deg within %g s" % (side, t_max))
    s90, s180, s360 = (e[0] for e in sol.y_events)
    t90, t180, t360 = (e[0] for e in sol.t_events)
    u_end, v_end = s360[0], s360[1]
    return {
        "advance": s90[3],                     # north distance at 90 deg heading change
        "transfer": abs(s90[4]),               # lateral distance at 90 deg
        "tactical": abs(s180[4]),              # lateral distance at 180 deg
        "t90": t90, "t180": t180, "t360": t360,
        "speed_ratio": math.hypot(u_end, v_end) / U0,
        "drift_deg": math.degrees(math.atan2(-v_end, u_end)),   # + = bow inside a stbd turn
        "r_degps": math.degrees(s360[2]),
    }


def print_characteristics(n):
    print("35 deg turning circle (RK45, events located on the dense output), SIMMAN 2008 from docs/mmg.md")
    print("%-9s %-14s %10s %8s %10s" % ("side", "quantity", "this [m]", "[L]", "SIMMAN [L]"))
    for name, side in (("starboard", +1), ("port", -1)):
        c = turning_characteristics(n, side)
        ref = SIMMAN[name]
        for label, key, r in (("advance", "advance", ref[0]), ("transfer", "transfer", ref[1]),
                              ("tactical diam", "tactical", ref[2])):
            print("%-9s %-14s %10.3f %8.3f %10.2f" % (name, label, c[key], c[key] / L, r))
        print("%-9s at 360 deg (t = %.1f s): U/U0 = %.3f, drift = %+.2f deg, r = %+.3f deg/s "
              "(90 deg at %.1f s, 180 deg at %.1f s)"
              % (name, c["t360"], c["speed_ratio"], c["drift_deg"], c["r_degps"],
                 c["t90"], c["t180"]))
    print("SIMMAN steady turn: U/U0 = 0.36-0.37, drift 19-21 deg")


def dump_csv(rhs, path, t_end=120.0):
    """The 120 s turn sampled every 1 s (dense output), in shipfit's run-file columns."""
    t_eval = np.arange(0.0, t_end + 0.5, 1.0)
    sol = simulate(rhs, t_end, t_eval=t_eval)
    with open(path, "w") as f:
        f.write("t_s,x_m,y_m,psi_deg,u_mps,v_mps,r_degps,delta_deg\n")
        for k, t in enumerate(sol.t):
            u, v, r, x, y, psi, delta = sol.y[:, k]
            delta = min(delta, RUDDER_MAX)      # saturated at the command, as the RHS sees it
            f.write("%.3f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n"
                    % (t, x, y, math.degrees(psi), u, v, math.degrees(r), math.degrees(delta)))
    print("wrote %s (%d rows)" % (path, sol.t.size))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeat", type=int, default=20, help="timed runs (default 20)")
    parser.add_argument("--characteristics", action="store_true",
                        help="35 deg turns to both sides until 360 deg, compared with SIMMAN")
    parser.add_argument("--dump", metavar="FILE.csv",
                        help="write the 120 s starboard turn sampled every 1 s")
    args = parser.parse_args()
    if args.repeat < 1:
        parser.error("--repeat must be >= 1")

    n = self_propulsion_revs()
    print("self-propulsion n = %.4f rps (X = 0 at U0 = %.3f m/s, delta = 0); J_P = %.4f"
          % (n, U0, U0 * (1.0 - W_P0) / (n * D_P)))

    rhs = make_rhs(n, RUDDER_MAX)
    us, nfev, nsteps = time_runs(rhs, args.repeat)
    print("35 deg starboard turn, 120 s, RK45 rtol=%g atol=1e-6*[U0,U0,U0/L,L,L,1,0.1]: "
          "%d accepted steps, %d RHS evaluations per run, median of %d runs"
          % (RTOL, nsteps, nfev, args.repeat))
    print("scipy_rk45_us_per_run: %.1f" % us)

    if args.characteristics:
        print_characteristics(n)
    if args.dump:
        dump_csv(rhs, args.dump)


if __name__ == "__main__":
    main()
