#!/usr/bin/env python3
"""Independent numpy/scipy reference of the harbour MMG model for the Esso Osaka 3 m model.

Purpose
-------
A second, independent implementation of shipfit's harbour model (cross-flow hull valid at any drift
angle, four-quadrant propeller, rudder inflow for a reversed or stopped propeller, Fujiwara wind)
exactly as docs/harbour.md (the shipfit contract) states it, used to

  * generate reference runs (trial CSV files sampled every 0.1 s) that the C++ implementation is
    checked against sample by sample (``generate OUTDIR``);
  * time scipy's RK45 (Dormand-Prince 5(4), ``solve_ivp(method="RK45")``) on a 120 s, 35 deg turn and
    a 120 s crash stop, as a baseline for shipfit's C++ integrators, and report the steady approach
    speed and the crash-stop characteristics (``time``);
  * check the closed-form cross-flow integrals against brute-force quadrature and the direction facts
    stated in docs/harbour.md (``selfcheck``);
  * write a SYNTHETIC campaign of nine noisy free-running records with an unmodelled rudder offset
    (``campaign OUTDIR``; trials/esso-campaign, docs/campaign.md).

Requirements: Python 3 with numpy and scipy. On Debian: ``apt-get install python3-scipy
python3-numpy`` and run with ``/usr/bin/python3 bench/esso_osaka_scipy.py`` (the pyenv python3 on PATH
in the development container has no scipy).

Parameters
----------
The Esso Osaka 3 m EFD parameter set of Miyauchi et al. (2022), J. Mar. Sci. Technol. 27(2),
1065-1083, as shipped by the Osaka University mmg-1p1r-simulator (NAOE-5thLab; input_csv/
MMG_params.csv and principal_particulars.csv; CC BY-NC 4.0 data). The values are embedded below
(EFD, PARTICULARS); no code of that simulator is used. The ten Fujiwara wind coefficients are the
values of the regression on the particulars (Fujiwara, Ueno & Nimura 1998); the regression is
implemented here too and asserted to reproduce them to 1e-9 when the module is loaded.

Model (docs/harbour.md, sections 1-6)
-------------------------------------
Earth frame x0 north, y0 east; psi clockwise from north. Body frame x forward, y starboard, origin at
midship. State [u, v_m, r, x0, y0, psi] (m/s, m/s, rad/s, m, m, rad): v_m is the sway velocity of the
midship point. delta > 0 is rudder to starboard and turns the ship to starboard; n is signed (rps).
U = sqrt(u^2 + v_m^2), beta_hat = atan2(v_m, u), v' = v_m/U, r' = r L/U (U < 1e-5: v' = r' = 1e-7,
U = 1e-7).

Equations of motion (moments about midship; IzJz' is I_zG + J_z, the inertia about G PLUS the added
inertia, so the yaw equation has (I_J + x_G^2 m)):
    (m + m_x) du/dt   - (m + m_y) v_m r - x_G m r^2 = X
    (m + m_y) dv_m/dt + x_G m dr/dt     + (m + m_x) u r = Y
    (I_J + x_G^2 m) dr/dt + x_G m dv_m/dt + x_G m u r   = N
Hull:      X_H = 1/2 rho L d [X0(beta_hat) u U + Xvr v_m r L],  X0 = X0F + (X0A - X0F) |beta_hat|/pi
           Y_H = 1/2 rho L d [Yv v_m |u| + Yr r L u] - 1/2 rho d CD I_Y
           N_H = 1/2 rho L^2 d [Nv v_m u + Nr r L |u|] - 1/2 rho d CD I_N
           I_Y = int w_Y |w_Y| dxi, I_N = int w_N |w_N| xi dxi over [-L/2, L/2], w = v_m + C r xi,
           in closed form (two-point Gauss-Legendre on each side of the zero of w for small C r).
Propeller: q = v' + xP r', w_P = wP0 - tauP |q| - CP q^2, (1 - w_P)_eff = 1 - w_P if u > 0 else 1,
           limited to [eps, 1]; J_s = u/(n D) (sign(u) 1e4 if |n| < eps; eps if |u| < eps);
           J = J_s (1 - w_P)_eff for u >= 0, J_s for u < 0.
           X_P = (1 - tP) rho n^2 D^4 (k0 + k1 J + k2 J^2) for n >= 0 (exactly 0 at n = 0);
           rho n^2 D^4 (c1 + c2 J_s) (J_s >= c3) or rho n^2 D^4 c0 (J_s < c3) for n < 0.
           Y_P, N_P: 0 for n >= 0, u >= 0; the a5..a7 / b5..b7 parabolas in J_s times (n P)^2 for
           n >= 0, u < 0; the piecewise-linear fY, fN (breaks -0.35, -0.06) times (n D)^2 for n < 0.
Rudder:    K* = K_T(J) (n > eps), X_P/(rho n^2 D^4) (n < -eps), 0 otherwise; u_P = u (1 - w_P)_eff.
           (a) n >= 0 and K* > 0: u_R = epsilon sqrt(eta [u_P + kappa (sqrt(u_P^2 + 8 K* n^2 D^2/pi)
               - u_P)]^2 + (1 - eta) u_P^2);
           (b) otherwise if u >= 0 (Kitagawa): w1 = epsilon u_P + n D kx_rev sqrt(8 |K*|/pi),
               w2 = epsilon u_P, S = eta sign(w1) w1^2 + (1 - eta) w2^2 + cpr u^2, u_R = sign(S) sqrt|S|;
           (c) otherwise u_R = u.
           v_R = -gamma (v_m + l_R r), gamma = gammaP if v_m + x_R r >= 0 else gammaN (side test with
           the geometric x_R, velocity with the lever l_R); alpha_R = delta - atan2(v_R, u_R);
           F_N = 1/2 rho A_R U_R^2 f_alpha sin(alpha_R), f_alpha = 6.13 Lambda/(Lambda + 2.25);
           X_R = -(1 - tR) F_N sin(delta), Y_R = -(1 + aH) F_N cos(delta),
           N_R = -(x_R + aH x_H) F_N cos(delta).
Wind:      true wind U_T from direction zeta (clockwise from north): w = -U_T (cos zeta, sin zeta);
           u_A = w_x cos psi + w_y sin psi - u, v_A = -w_x sin psi + w_y cos psi - v_m,
           gamma_A = atan2(-v_A, -u_A); X_A = 1/2 rho_a U_A^2 A_T C_X, Y_A = ... A_L C_Y,
           N_A = ... A_L L C_N, C_X = X0 + X1 cos g + X3 cos 3g + X5 cos 5g,
           C_Y = -(Y1 sin g + Y3 sin 3g + Y5 sin 5g), C_N = -(N1 sin g + N2 sin 2g + N3 sin 3g).
           Always evaluated (also at U_T = 0: the ship feels the air of its own motion).

Inputs and integration (docs/harbour.md section 7)
--------------------------------------------------
Reference runs: the inputs (delta deg, n rps, U_T m/s, zeta deg) are tables sampled every 0.1 s and
are interpolated linearly between samples (directions unwrapped first). Each 0.1 s interval is
integrated separately (input kinks are step boundaries; an interval in which n changes sign is split
at the zero of n) with solve_ivp(method="DOP853", rtol=1e-11, atol=1e-12*[U0, U0, U0/L, L, L, 1]).
``generate`` repeats every run with both tolerances halved and, as an independent check, with the
classical RK4 at 10 steps per sample (the scheme of docs/harbour.md section 7 with linear inputs), and
prints the largest position and heading differences.

Reference runs (all start at x0 = y0 = psi = 0 with u > 0, v_m = r = 0; U0 = 0.3163 m/s):
  turn35              U0, n = 8, rudder 0 -> +35 deg between t = 5.0 and 5.1 s, 150 s
  zigzag20            U0, n = 8, +20/+20 zigzag from t = 5 s, switched on the simulated heading at
                      the sample times (the rudder runs +-20 -> -+20 within the next sample), 150 s
  crashstop           U0, n = +8 -> -8 between t = 5.0 and 5.1 s, rudder 0, 150 s (dead in the water
                      (u <= 0.01 U0) at about 92 s, sternway from about 94 s)
  lowspeed_reversing  u = 0.15, n +6, 0, -6, 0, +4 rps with 1-2 s ramps, rudder steps of 1 s between
                      0 and +-30 deg, 150 s (u < 0 from about 101 to 139 s)
  drift               u = 0.05, n = 0, rudder 0, 2 m/s true wind from 90 deg (starboard beam), 60 s
  berthing            u = 0.3, n = 5 -> pseudo-random levels in (-8, 8) with 1-3 s ramps and three
                      holds at exactly 0; rudder a sum of three sines within +-35 deg; wind 1-3 m/s
                      gusting, direction veering 310 -> 20 -> 310 deg (crosses north; written wrapped
                      to [0, 360)), fixed seed, 150 s

Timing: solve_ivp(method="RK45", rtol=1e-6, atol=1e-6*[U0, U0, U0/L, L, L, 1]) with constant inputs,
U0 = the steady straight-ahead speed at n = 8 rps, delta = 0, U_T = 0 (found with brentq).

Campaign (``campaign OUTDIR``)
------------------------------
Nine free-running records at 10 Hz, 125-150 s, all ahead at constant revolutions (8-10 rps), each from
the steady straight approach at its n (u = the speed with X = 0, v_m = r = 0, at the origin on heading
0) with the execute at t = 5 s: turns +-35 and +-20 deg, zigzags +-10/10 and +-20/20 switched when the
simulated heading change from the execute reaches the check, and a random-steering record (orders
uniform in +-25 deg held 4-12 s). The rudder moves at 20 deg/s (the ship's rudder_rate_max_degps).
Unmodelled asymmetry: the ACTUAL rudder is the recorded delta_deg + 1.0 deg (a rudder zero offset the
file does not show). Correlated noise: stationary AR(1) with correlation 0.95 between 0.1 s samples on
x, y (sigma 0.05 m), psi (0.3 deg), u, v (0.005 m/s), r (0.1 deg/s); delta_deg and n_rps are exact.
Calm air: the air of the ship's own motion acts (docs/harbour.md). DOP853 rtol 1e-10 per sample, fixed
seeds (numpy default_rng([20260622, record index])): the files are the same on every run. Columns
t_s,x_m,y_m,psi_deg,u_mps,v_mps,r_degps,delta_deg,n_rps with # manoeuvre: (not for the random record)
and # execute_time_s:; OUTDIR/campaign.json lists per record the inputs, the truth's speeds, headings,
drift, zigzag switch times and overshoots and the realised noise RMS.

Usage
-----
  esso_osaka_scipy.py generate OUTDIR     six reference runs (turn35, zigzag20, crashstop,
                                          lowspeed_reversing, drift, berthing) as trial CSV files
  esso_osaka_scipy.py selfcheck           quadrature and direction checks, PASS/FAIL per check
  esso_osaka_scipy.py campaign OUTDIR     nine noisy records (turns +-35, +-20; zigzags +-10/10,
                                          +-20/20; random steering) and campaign.json, below
  esso_osaka_scipy.py time [--repeat N]   best-of-N RK45 timings as JSON, with the steady approach
                                          speed and the crash-stop characteristics
"""

import argparse
import json
import math
import os
import sys
import time

import numpy as np
import scipy
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

# --------------------------------------------------------------------------------------------
# Parameters: Esso Osaka 3 m model, EFD set of Miyauchi et al. 2022 as shipped by the Osaka
# University mmg-1p1r-simulator (input_csv/MMG_params.csv; CC BY-NC 4.0 data). Names as in
# docs/harbour.md section 9 (the simulator's names in the comments).
# --------------------------------------------------------------------------------------------
EFD = {
    "mx": 0.0467,          # massx_nd: surge added mass / (1/2 rho L^2 d)
    "my": 0.2579,          # massy_nd: sway added mass / (1/2 rho L^2 d)
    "IzJz": 0.0286,        # IzzJzz_nd: (I_zG + J_z) / (1/2 rho L^4 d), NOT J_z alone
    "X0F": -0.02139,       # xuu_nd: resistance ahead
    "X0A": -0.03189,       # coeff_drag_aft: resistance astern
    "Xvr": -0.0081,        # xvr_nd
    "Yv": -0.3728,         # yv_nd
    "Yr": 0.116,           # yr_nd
    "Nv": -0.1458,         # nv_nd
    "Nr": -0.04849,        # nr_nd
    "CD": 0.9665,          # coeff_drag_sway: cross-flow drag coefficient
    "CrY": 2.217,          # cry_cross_flow
    "CrN": 0.8097,         # crn_cross_flow
    "k0": 0.3278, "k1": -0.3323, "k2": -0.156,      # kt_coeff0..2
    "tP": 0.22,            # t_prop
    "wP0": 0.614,          # w_prop_zero
    "tauP": 0.871,         # tau_prop
    "CP": -0.359,          # coeff_cp_prop
    "xP": -0.517,          # xp_prop_nd
    "a0": -7.9e-05, "a1": 0.00799, "a2": -0.00493, "a3": -0.00587,      # ai_coeff_prop0..7
    "a4": -0.000558, "a5": 0.00508, "a6": 0.0017, "a7": 0.000916,
    "b0": 3.5e-05, "b1": -0.00317, "b2": 0.00196, "b3": 0.00233,        # bi_coeff_prop0..7
    "b4": 0.000225, "b5": -0.00216, "b6": 6.27e-05, "b7": 6.25e-05,
    "c0": -0.251, "c1": -0.175, "c2": 0.33, "c3": -0.233,               # ci_coeff_prop0..3
    "Jsyn": -0.35, "Jsyn0": -0.06,   # break points of fY, fN (constants of the simulator's code)
    "tR": 0.19,            # t_rudder
    "aH": 0.393,           # ah_rudder
    "xH": -0.45,           # xh_rudder_nd
    "lR": -1.08,           # lr_rudder_nd (outside the file's own search bounds; used as is)
    "kx": 0.288,           # kx_rudder (kappa = kx / epsilon)
    "kx_rev": 0.144,       # kx_rudder_reverse
    "epsilon": 1.42,       # epsilon_rudder
    "cpr": -0.176,         # cpr_rudder
    "gammaN": 0.4406,      # gammaN_rudder (v_m + x_R r < 0)
    "gammaP": 0.3506,      # gammaP_rudder (v_m + x_R r >= 0)
    # Unused with the switches of docs/harbour.md section 8 (kept for completeness):
    "Jmin": -0.5, "alphaP": 1.5, "uR0": 0.14,
    # Fujiwara wind coefficients of this ship (the regression on PARTICULARS, see fujiwara()).
    "wind_X0": -0.010466204998894673, "wind_X1": -0.8219919564319993,
    "wind_X3": 0.060273613257497895, "wind_X5": 0.0445582213610391,
    "wind_Y1": 1.0581720825172258, "wind_Y3": 0.0023214632949092665,
    "wind_Y5": -0.015293451706738998,
    "wind_N1": -0.03072779808740956, "wind_N2": 0.10411637035092246,
    "wind_N3": -0.0008803014758436215,
}

# Principal particulars (input_csv/principal_particulars.csv of the same simulator).
PARTICULARS = {
    "L": 3.0,              # lpp [m]
    "B": 0.48925,          # breadth [m]
    "d": 0.20114,          # draft [m]
    "mass_nd": 0.27078,    # m / (1/2 rho L^2 d): m = 244.6 kg
    "xG_nd": 0.03119,      # x_G / L, + forward of midship
    "rho": 998.0,          # rho_fresh [kg/m^3]
    "D_P": 0.084,          # dia_prop [m]
    "pitch_ratio": 0.7151, # pitchr
    "A_R": 0.01063,        # area_rudder [m^2]
    "Lambda": 1.539,       # lambda_rudder
    "x_R": -1.5,           # x_location_rudder [m] (dimensional)
    "rho_air": 1.225,      # [kg/m^3]
    "A_T": 0.13544,        # area_projected_trans [m^2]
    "A_L": 0.52038,        # area_projected_lateral [m^2]
    "A_OD": 0.1423,        # AOD [m^2]
    "LCW": -0.01299,       # [m]
    "LCBR": -0.06209,      # [m]
    "HBR": 0.294,          # [m]
    "HC": 0.10359,         # [m]
    "SBW": 0.48925,        # [m]
}

SHIP_ID = "esso-osaka-3m"
EPS = sys.float_info.epsilon    # "machine eps" of docs/harbour.md (2.22e-16)


def fujiwara(p):
    """Fujiwara et al. (1998) wind coefficients (X0, X1, X3, X5, Y1, Y3, Y5, N1, N2, N3) from the
    particulars, as docs/harbour.md section 6 writes the regression (L = Lpp, B = SBW)."""
    L_, B_ = p["L"], p["SBW"]
    AT, AL, AOD = p["A_T"], p["A_L"], p["A_OD"]
    LCW, LCBR, HBR, HC = p["LCW"], p["LCBR"], p["HBR"], p["HC"]
    x0 = -0.330 + 0.293 * B_ * HBR / AT + 0.0193 * LCW / HC + 0.682 * AOD / L_ ** 2
    x1 = (-1.353 + 1.700 * AL / (L_ * B_) + 2.870 * L_ * HC / AL - 0.463 * L_ * HBR / AL
          - 0.570 * AOD / AL - 6.640 * AT / (L_ * B_) - 0.0123 * L_ ** 2 / AT + 0.0202 * L_ / HC)
    x3 = (0.830 - 0.413 * AL / (L_ * HBR) - 0.0827 * AL / AT - 0.563 * L_ * HC / AL
          + 0.804 * AOD / AL - 5.670 * AOD / L_ ** 2 + 0.0401 * LCW / HC - 0.132 * LCBR / L_)
    x5 = 0.0372 - 0.0075 * AL / AOD - 0.103 * LCBR / L_ + 0.0921 * AL / (L_ * B_)
    y1 = (0.684 + 0.717 * LCBR / L_ - 3.220 * LCW / L_ + 0.0281 * AL / AOD + 0.0661 * LCW / HC
          + 0.298 * AT / (B_ * HBR))
    y3 = (-0.400 + 0.282 * AL / (L_ * B_) + 0.307 * L_ * HC / AL + 0.0519 * LCBR / L_
          + 0.0526 * B_ / HBR - 0.0814 * AOD / AL + 0.0582 * AT / (B_ * HBR))
    y5 = (0.122 - 0.166 * AL / (L_ * B_) - 0.0054 * L_ / HBR - 0.0481 * LCBR / L_
          - 0.0136 * B_ ** 2 / AT + 0.0864 * LCW / L_ - 0.0297 * LCW * HC / AL)
    n1 = (0.299 + 1.710 * LCW / L_ + 0.183 * L_ * HC / AL - 1.09 * AT / AL - 0.0442 * LCW / HC
          - 0.289 * AL / (L_ * B_) + 4.24 * AT / L_ ** 2 - 0.0646 * B_ ** 2 / AT
          + 0.0306 * LCBR / L_)
    n2 = (0.117 + 0.123 * LCBR / L_ - 0.323 * LCW / L_ + 0.0041 * AL / AOD - 0.166 * AT / B_ ** 2
          - 0.0109 * L_ / HBR + 0.174 * AT / (B_ * HBR) + 0.214 * AL / (L_ * B_)
          - 1.06 * AL / L_ ** 2)
    n3 = 0.023 + 0.0385 * LCBR / L_ - 0.0339 * AT / (B_ * HBR) + 0.0023 * AL / AT
    return (x0, x1, x3, x5, y1, y3, y5, n1, n2, n3)


WIND_NAMES = ("X0", "X1", "X3", "X5", "Y1", "Y3", "Y5", "N1", "N2", "N3")
WIND_REGRESSION_ERROR = max(abs(a - EFD["wind_" + k]) for k, a in zip(WIND_NAMES, fujiwara(PARTICULARS)))
assert WIND_REGRESSION_ERROR < 1e-9, "Fujiwara regression does not reproduce the wind coefficients"

# --------------------------------------------------------------------------------------------
# Derived dimensional constants (module-level floats: the right-hand side is scalar Python).
# --------------------------------------------------------------------------------------------
L = PARTICULARS["L"]
DRAFT = PARTICULARS["d"]
RHO = PARTICULARS["rho"]
RHO_AIR = PARTICULARS["rho_air"]
D_P = PARTICULARS["D_P"]
PITCH = D_P * PARTICULARS["pitch_ratio"]          # P = 0.06007 m
A_R = PARTICULARS["A_R"]
LAMBDA = PARTICULARS["Lambda"]
X_R = PARTICULARS["x_R"]
A_T, A_L = PARTICULARS["A_T"], PARTICULARS["A_L"]

HALF_RHO_LD = 0.5 * RHO * L * DRAFT
HALF_RHO_L2D = HALF_RHO_LD * L
HALF_RHO_L4D = HALF_RHO_L2D * L * L
MASS = PARTICULARS["mass_nd"] * HALF_RHO_L2D      # 244.6 kg
X_G = PARTICULARS["xG_nd"] * L                    # 0.0936 m
M_X = EFD["mx"] * HALF_RHO_L2D
M_Y = EFD["my"] * HALF_RHO_L2D
I_J = EFD["IzJz"] * HALF_RHO_L4D                  # I_zG + J_z

# Mass matrix of the midship-origin equations (docs/harbour.md section 2):
#   [m+m_x  0        0               ] [du/dt  ]
#   [0      m+m_y    x_G m           ] [dv_m/dt]
#   [0      x_G m    I_J + x_G^2 m   ] [dr/dt  ]
M11 = MASS + M_X
M22 = MASS + M_Y
M23 = X_G * MASS
M33 = I_J + X_G * X_G * MASS
DET = M22 * M33 - M23 * M23

# Hull.
X0F, X0A, XVR = EFD["X0F"], EFD["X0A"], EFD["Xvr"]
YV, YR, NV, NR = EFD["Yv"], EFD["Yr"], EFD["Nv"], EFD["Nr"]
CD, CRY, CRN = EFD["CD"], EFD["CrY"], EFD["CrN"]
HALF_RHO_D_CD = 0.5 * RHO * DRAFT * CD

# Propeller.
K0, K1, K2 = EFD["k0"], EFD["k1"], EFD["k2"]
T_P, W_P0, TAU_P, C_P, XP = EFD["tP"], EFD["wP0"], EFD["tauP"], EFD["CP"], EFD["xP"]
A0, A1, A2, A3, A4, A5, A6, A7 = (EFD["a%d" % i] for i in range(8))
B0, B1, B2, B3, B4, B5, B6, B7 = (EFD["b%d" % i] for i in range(8))
C0, C1, C2, C3 = (EFD["c%d" % i] for i in range(4))
JSYN, JSYN0 = EFD["Jsyn"], EFD["Jsyn0"]
RHO_D4 = RHO * D_P ** 4

# Rudder.
T_R, A_H = EFD["tR"], EFD["aH"]
X_H = EFD["xH"] * L                               # -1.35 m
L_R = EFD["lR"] * L                               # -3.24 m
EPSILON, KX, KX_REV, CPR = EFD["epsilon"], EFD["kx"], EFD["kx_rev"], EFD["cpr"]
GAMMA_N, GAMMA_P = EFD["gammaN"], EFD["gammaP"]
H_R = math.sqrt(A_R * LAMBDA)                     # 0.1279 m
ETA = D_P / H_R                                   # 0.6567
KAPPA = KX / EPSILON                              # 0.2028
F_ALPHA = 6.13 * LAMBDA / (LAMBDA + 2.25)         # 2.4899
X_R_AH_XH = X_R + A_H * X_H                       # -2.031 m

# Wind.
WX0, WX1, WX3, WX5 = (EFD["wind_" + k] for k in ("X0", "X1", "X3", "X5"))
WY1, WY3, WY5 = (EFD["wind_" + k] for k in ("Y1", "Y3", "Y5"))
WN1, WN2, WN3 = (EFD["wind_" + k] for k in ("N1", "N2", "N3"))
HALF_RHO_AIR = 0.5 * RHO_AIR

# Sampling and tolerances.
DT = 0.1                                          # sample interval of the inputs and outputs [s]
N_APPROACH = 8.0                                  # approach revolutions [rps]
REF_RTOL = 1e-11                                  # reference runs (DOP853)
REF_ATOL_FACTOR = 1e-12
TIME_RTOL = 1e-6                                  # timing runs (RK45)
TIME_ATOL_FACTOR = 1e-6

# Above this ratio |v_m| / (|C r| L/2) the closed form loses digits to cancellation (in I_N as the
# cube of the ratio); the integrals then come from two-point Gauss-Legendre per piece (exact too).
CLOSED_FORM_MAX_RATIO = 10.0
GL_NODE = 1.0 / math.sqrt(3.0)


# --------------------------------------------------------------------------------------------
# Hull cross-flow integrals
# --------------------------------------------------------------------------------------------
def _gauss_pieces(v, c, moment):
    """int over [-L/2, L/2] of w|w| (times xi if moment), w = v + c xi, by two-point Gauss-Legendre
    on each side of the zero of w (the integrand is a polynomial of degree <= 3 on each piece, so
    the rule is exact)."""
    h = 0.5 * L
    edges = [-h, h]
    if c != 0.0:
        xs = -v / c
        if -h < xs < h:
            edges = [-h, xs, h]
    total = 0.0
    for a, b in zip(edges[:-1], edges[1:]):
        mid, half = 0.5 * (a + b), 0.5 * (b - a)
        for xi in (mid - half * GL_NODE, mid + half * GL_NODE):
            w = v + c * xi
            total += half * (w * abs(w) * xi if moment else w * abs(w))
    return total


def cross_flow_integral(v, c, moment):
    """Closed form (docs/harbour.md section 3) of int w|w| dxi (moment=False) or int w|w| xi dxi
    (moment=True) over [-L/2, L/2], w = v + c xi; Gauss-Legendre per piece for small c."""
    a = 0.5 * L * c
    if a == 0.0 or abs(v) > CLOSED_FORM_MAX_RATIO * abs(a):
        return _gauss_pieces(v, c, moment)
    sp, sm = v + a, v - a
    dF = (sp * sp * abs(sp) - sm * sm * abs(sm)) / 3.0
    if not moment:
        return dF / c
    dG = (sp ** 3 * abs(sp) - sm ** 3 * abs(sm)) / 4.0
    return (dG - v * dF) / (c * c)


def cross_flow_integrals(v, r):
    """(I_Y, I_N) of the hull model: w_Y = v_m + CrY r xi, w_N = v_m + CrN r xi."""
    return cross_flow_integral(v, CRY * r, False), cross_flow_integral(v, CRN * r, True)


def cross_flow_integrals_bruteforce(v, r, panels=10000):
    """(I_Y, I_N) by composite Simpson on `panels` equal panels (panels + 1 = 10001 points)."""
    xi = np.linspace(-0.5 * L, 0.5 * L, panels + 1)
    wts = np.ones(panels + 1)
    wts[1:-1:2], wts[2:-1:2] = 4.0, 2.0
    wts *= (L / panels) / 3.0
    wy = v + CRY * r * xi
    wn = v + CRN * r * xi
    return float(wts @ (wy * np.abs(wy))), float(wts @ (wn * np.abs(wn) * xi))


# --------------------------------------------------------------------------------------------
# Forces and right-hand side
# --------------------------------------------------------------------------------------------
def forces(u, v, r, psi, delta, n, wind_speed, wind_dir, parts=False):
    """Total external force (X, Y, N) [N, N, N m about midship] on the ship.

    delta [rad] (+ = starboard), n [rps] (signed), wind_speed U_T [m/s] and wind_dir zeta [rad]
    (the direction the true wind comes from, clockwise from north). With parts=True a dict of the
    hull, propeller, rudder and wind parts (and the intermediate quantities) is returned instead."""
    # Derived kinematics with the guard of docs/harbour.md section 1.
    U = math.sqrt(u * u + v * v)
    beta_hat = math.atan2(v, u)
    if U < 1e-5:
        vp = rp = 1e-7
        U = 1e-7
    else:
        vp = v / U
        rp = r * L / U

    # Hull (cross-flow model).
    x0 = X0F + (X0A - X0F) * abs(beta_hat) / math.pi
    iy, i_n = cross_flow_integrals(v, r)
    X_H = HALF_RHO_LD * (x0 * u * U + XVR * v * r * L)
    Y_H = HALF_RHO_LD * (YV * v * abs(u) + YR * r * L * u) - HALF_RHO_D_CD * iy
    N_H = HALF_RHO_L2D * (NV * v * u + NR * r * L * abs(u)) - HALF_RHO_D_CD * i_n

    # Propeller: wake, advance ratios, thrust (four quadrants), lateral force and moment.
    q = vp + XP * rp
    w_p = W_P0 - TAU_P * abs(q) - C_P * q * q
    omw = (1.0 - w_p) if u > 0.0 else 1.0
    omw = min(max(omw, EPS), 1.0)
    if abs(u) < EPS:
        js = EPS
    elif abs(n) < EPS:
        js = math.copysign(1e4, u)
    else:
        js = u / (n * D_P)
    j = js * omw if u >= 0.0 else js
    kt = K0 + K1 * j + K2 * j * j
    n2 = n * n
    if n > 0.0:
        X_P = (1.0 - T_P) * RHO_D4 * n2 * kt
    elif n < 0.0:
        c_astern = (C1 + C2 * js) if js >= C3 else C0
        X_P = RHO_D4 * n2 * c_astern
    else:
        X_P = 0.0                               # n = 0: exactly no thrust
    if n >= 0.0:
        if u >= 0.0:
            Y_P = N_P = 0.0
        else:
            f = (n * PITCH) ** 2
            Y_P = HALF_RHO_LD * f * (A5 * js * js + A6 * js + A7)
            N_P = HALF_RHO_L2D * f * (B5 * js * js + B6 * js + B7)
    else:
        if js < JSYN:
            fy, fn = A2 + A3 * js, B2 + B3 * js
        elif js <= JSYN0:
            fy, fn = A0 + A1 * js, B0 + B1 * js
        else:
            fy, fn = A4, B4
        f = (n * D_P) ** 2
        Y_P = HALF_RHO_LD * f * fy
        N_P = HALF_RHO_L2D * f * fn

    # Rudder: propeller loading seen by the rudder, inflow cases (a)/(b)/(c), Fujii normal force.
    if n > EPS:
        k_star = kt
    elif n < -EPS:
        k_star = X_P / (RHO_D4 * n2)
    else:
        k_star = 0.0
    u_p = u * omw
    if n >= 0.0 and k_star > 0.0:
        inner = u_p + KAPPA * (math.sqrt(u_p * u_p + 8.0 * k_star * n2 * D_P * D_P / math.pi) - u_p)
        u_r = EPSILON * math.sqrt(ETA * inner * inner + (1.0 - ETA) * u_p * u_p)
        case = "a"
    elif u >= 0.0:
        w1 = EPSILON * u_p + n * D_P * KX_REV * math.sqrt(8.0 * abs(k_star) / math.pi)
        w2 = EPSILON * u_p
        s = ETA * math.copysign(w1 * w1, w1) + (1.0 - ETA) * w2 * w2 + CPR * u * u
        u_r = math.copysign(math.sqrt(abs(s)), s) if s != 0.0 else 0.0
        case = "b"
    else:
        u_r = u
        case = "c"
    gamma = GAMMA_P if v + X_R * r >= 0.0 else GAMMA_N
    v_r = -gamma * (v + L_R * r)
    alpha_r = delta - math.atan2(v_r, u_r)
    f_n = 0.5 * RHO * A_R * (u_r * u_r + v_r * v_r) * F_ALPHA * math.sin(alpha_r)
    cd, sd = math.cos(delta), math.sin(delta)
    X_Rd = -(1.0 - T_R) * f_n * sd
    Y_Rd = -(1.0 + A_H) * f_n * cd
    N_Rd = -X_R_AH_XH * f_n * cd

    # Wind (relative to the ship's velocity over ground, no current).
    wx = -wind_speed * math.cos(wind_dir)
    wy = -wind_speed * math.sin(wind_dir)
    cpsi, spsi = math.cos(psi), math.sin(psi)
    u_a = wx * cpsi + wy * spsi - u
    v_a = -wx * spsi + wy * cpsi - v
    q_a = HALF_RHO_AIR * (u_a * u_a + v_a * v_a)
    g = math.atan2(-v_a, -u_a)
    c_x = WX0 + WX1 * math.cos(g) + WX3 * math.cos(3.0 * g) + WX5 * math.cos(5.0 * g)
    c_y = -(WY1 * math.sin(g) + WY3 * math.sin(3.0 * g) + WY5 * math.sin(5.0 * g))
    c_n = -(WN1 * math.sin(g) + WN2 * math.sin(2.0 * g) + WN3 * math.sin(3.0 * g))
    X_A = q_a * A_T * c_x
    Y_A = q_a * A_L * c_y
    N_A = q_a * A_L * L * c_n

    if parts:
        return {"hull": (X_H, Y_H, N_H), "prop": (X_P, Y_P, N_P), "rudder": (X_Rd, Y_Rd, N_Rd),
                "wind": (X_A, Y_A, N_A), "J_s": js, "J": j, "K_star": k_star, "u_R": u_r,
                "v_R": v_r, "alpha_R": alpha_r, "case": case, "gamma_A": g,
                "C_X": c_x, "C_Y": c_y, "C_N": c_n}
    return X_H + X_P + X_Rd + X_A, Y_H + Y_P + Y_Rd + Y_A, N_H + N_P + N_Rd + N_A


def f(t, state, inputs):
    """Right-hand side d/dt [u, v_m, r, x0, y0, psi]; inputs(t) -> (delta rad, n rps, U_T m/s,
    zeta rad)."""
    u, v, r, _x, _y, psi = state
    delta, n, wind_speed, wind_dir = inputs(t)
    X, Y, N = forces(u, v, r, psi, delta, n, wind_speed, wind_dir)
    fx = X + M22 * v * r + X_G * MASS * r * r
    fy = Y - M11 * u * r
    fn = N - X_G * MASS * u * r
    cp, sp = math.cos(psi), math.sin(psi)
    return [fx / M11, (M33 * fy - M23 * fn) / DET, (M22 * fn - M23 * fy) / DET,
            u * cp - v * sp, u * sp + v * cp, r]


def constant_inputs(delta_deg, n, wind_speed=0.0, wind_dir_deg=0.0):
    value = (math.radians(delta_deg), n, wind_speed, math.radians(wind_dir_deg))
    return lambda t: value


def steady_speed(n, lo=0.01, hi=3.0):
    """Straight-ahead speed u with X = 0 at revolutions n, delta = 0, U_T = 0 (own air only)."""
    return brentq(lambda u: forces(u, 0.0, 0.0, 0.0, 0.0, n, 0.0, 0.0)[0], lo, hi,
                  xtol=1e-15, rtol=4 * EPS)


U0 = steady_speed(N_APPROACH)
STATE_SCALE = np.array([U0, U0, U0 / L, L, L, 1.0])


# --------------------------------------------------------------------------------------------
# Table-driven integration (reference runs)
# --------------------------------------------------------------------------------------------
def _interval_inputs(t0, t1, a, b):
    """Linear interpolation of the input vector a (at t0) -> b (at t1), all in rad / rps / m/s."""
    h = t1 - t0
    d0, n0, s0, z0 = a
    dd, dn, ds, dz = b[0] - d0, b[1] - n0, b[2] - s0, b[3] - z0

    def inputs(t):
        x = (t - t0) / h
        return (d0 + x * dd, n0 + x * dn, s0 + x * ds, z0 + x * dz)

    return inputs


def integrate_interval(state, t0, t1, a, b, method="DOP853", rtol=REF_RTOL,
                       atol_factor=REF_ATOL_FACTOR):
    """State at t1 from state at t0 with inputs linear from a (t0) to b (t1). An interval in which n
    changes sign is split at the zero of n (the thrust jumps there). Returns (state, nfev)."""
    inputs = _interval_inputs(t0, t1, a, b)
    cuts = [t0, t1]
    if a[1] * b[1] < 0.0:
        cuts = [t0, t0 + (t1 - t0) * a[1] / (a[1] - b[1]), t1]
    nfev = 0
    y = np.asarray(state, dtype=float)
    for ta, tb in zip(cuts[:-1], cuts[1:]):
        if method == "RK4":
            y, ne = _rk4(inputs, y, ta, tb, 10)
        else:
            sol = solve_ivp(f, (ta, tb), y, method=method, rtol=rtol,
                            atol=atol_factor * STATE_SCALE, args=(inputs,))
            if not sol.success:
                raise RuntimeError("integration failed at t = %g: %s" % (ta, sol.message))
            y, ne = sol.y[:, -1], sol.nfev
        nfev += ne
    return y, nfev


def _rk4(inputs, y, ta, tb, steps):
    """Classical RK4 with `steps` equal steps (inputs evaluated at the stage times)."""
    h = (tb - ta) / steps
    y = np.array(y, dtype=float)
    for k in range(steps):
        t = ta + k * h
        k1 = np.array(f(t, y, inputs))
        k2 = np.array(f(t + 0.5 * h, y + 0.5 * h * k1, inputs))
        k3 = np.array(f(t + 0.5 * h, y + 0.5 * h * k2, inputs))
        k4 = np.array(f(t + h, y + h * k3, inputs))
        y = y + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return y, 4 * steps


def _to_rad_inputs(delta_deg, n, wind_speed, wind_dir_unwrapped_deg):
    return (math.radians(delta_deg), n, wind_speed, math.radians(wind_dir_unwrapped_deg))


def run_tables(state0, delta_deg, n, wind_speed, wind_dir_deg, controller=None, **kw):
    """Integrate sample to sample. The tables are numpy arrays at t_k = k DT (the direction is
    unwrapped here). controller(k, state_k, delta_deg) may overwrite delta_deg[k + 1] from the state
    at sample k (the zigzag). Returns (states [K x 6], delta_deg, nfev)."""
    delta_deg = np.array(delta_deg, dtype=float)
    dir_unwrapped = np.degrees(np.unwrap(np.radians(wind_dir_deg)))
    K = len(delta_deg)
    states = np.empty((K, 6))
    states[0] = state0
    nfev = 0
    for k in range(K - 1):
        if controller is not None:
            controller(k, states[k], delta_deg)
        t0, t1 = k / 10.0, (k + 1) / 10.0
        a = _to_rad_inputs(delta_deg[k], n[k], wind_speed[k], dir_unwrapped[k])
        b = _to_rad_inputs(delta_deg[k + 1], n[k + 1], wind_speed[k + 1], dir_unwrapped[k + 1])
        states[k + 1], ne = integrate_interval(states[k], t0, t1, a, b, **kw)
        nfev += ne
    return states, delta_deg, nfev


# --------------------------------------------------------------------------------------------
# The six reference runs
# --------------------------------------------------------------------------------------------
def _times(t_end):
    return np.arange(int(round(t_end / DT)) + 1) / 10.0


def _breakpoints(t, points):
    """Piecewise-linear schedule through (time, value) points, sampled at t."""
    tp, vp = zip(*points)
    return np.interp(t, tp, vp)


def _approach(u=None):
    return np.array([U0 if u is None else u, 0.0, 0.0, 0.0, 0.0, 0.0])


def run_specs():
    """Dict name -> (state0, t, delta_deg, n, wind_speed, wind_dir_deg, controller)."""
    specs = {}

    # (a) 35 deg turn: steady approach at n = 8, rudder 0 -> +35 deg in the sample after t = 5 s.
    t = _times(150.0)
    delta = np.where(t > 5.0 + 1e-9, 35.0, 0.0)
    z = np.zeros_like(t)
    specs["turn35"] = (_approach(), t, delta, z + N_APPROACH, z.copy(), z.copy(), None)

    # (b) +20/+20 zigzag, switched on the simulated heading at the sample times.
    t = _times(150.0)
    delta = np.where(t > 5.0 + 1e-9, 20.0, 0.0)
    z = np.zeros_like(t)
    k_exec = int(round(5.0 / DT))

    def zigzag(k, state, delta_deg):
        if k <= k_exec:
            return
        psi = math.degrees(state[5])
        if delta_deg[k] > 0.0 and psi >= 20.0:
            delta_deg[k + 1:] = -20.0
        elif delta_deg[k] < 0.0 and psi <= -20.0:
            delta_deg[k + 1:] = 20.0

    specs["zigzag20"] = (_approach(), t, delta, z + N_APPROACH, z.copy(), z.copy(), zigzag)

    # (c) crash stop: n +8 -> -8 rps in the sample after t = 5 s, rudder 0. 150 s: the ship is
    # dead in the water only after about 88 s (u <= 0.01 U0) and then gathers sternway.
    t = _times(150.0)
    z = np.zeros_like(t)
    n = np.where(t > 5.0 + 1e-9, -N_APPROACH, N_APPROACH)
    specs["crashstop"] = (_approach(), t, z.copy(), n, z.copy(), z.copy(), None)

    # (d) low speed with reversing: n +6, 0, -6, 0, +4 rps with 1-2 s ramps, rudder +-30 deg. The
    # astern phase is long enough for sternway (u < 0 from about 101 s to 139 s), so the run covers
    # n < 0 with u > 0 and u < 0, n = 0 with u < 0 (rudder case (c)) and n > 0 with u < 0.
    t = _times(150.0)
    z = np.zeros_like(t)
    n = _breakpoints(t, [(0, 6), (5, 6), (6, 0), (10, 0), (12, -6), (110, -6), (111, 0),
                         (120, 0), (122, 4), (150, 4)])
    delta = _breakpoints(t, [(0, 0), (5, 0), (6, 30), (40, 30), (41, -30), (75, -30), (76, 30),
                             (100, 30), (101, 0), (125, 0), (126, -30), (150, -30)])
    specs["lowspeed_reversing"] = (_approach(0.15), t, delta, n, z.copy(), z.copy(), None)

    # (e) drift: nearly at rest, propeller stopped, 2 m/s true wind from the starboard beam.
    t = _times(60.0)
    z = np.zeros_like(t)
    specs["drift"] = (_approach(0.05), t, z.copy(), z.copy(), z + 2.0, z + 90.0, None)

    # (f) berthing: smooth pseudo-random rudder, n through 0 several times (with holds at exactly
    # 0), gusting wind with a slowly veering direction that crosses north (wrapped to [0, 360)).
    t = _times(150.0)
    rng = np.random.default_rng(20220607)
    periods = (rng.uniform(40.0, 70.0), rng.uniform(15.0, 30.0), rng.uniform(6.0, 12.0))
    phases = rng.uniform(0.0, 2.0 * math.pi, 3)
    delta = sum(amp * np.sin(2.0 * math.pi * t / per + ph)
                for amp, per, ph in zip((17.0, 11.0, 6.0), periods, phases))
    levels = [5.0, rng.uniform(2.0, 8.0), 0.0, -rng.uniform(3.0, 8.0), rng.uniform(2.0, 8.0),
              -rng.uniform(2.0, 8.0), 0.0, rng.uniform(3.0, 8.0), -rng.uniform(2.0, 8.0),
              0.0, rng.uniform(2.0, 8.0), -rng.uniform(2.0, 8.0)]
    pts, tk = [(0.0, 5.0)], 0.0
    for lev_prev, lev in zip(levels[:-1], levels[1:]):
        tk = round(tk + rng.uniform(6.0, 14.0), 1)            # hold the previous level
        pts.append((tk, lev_prev))
        tk = round(tk + rng.uniform(1.0, 3.0), 1)             # ramp to the next one
        pts.append((tk, round(lev, 2)))
    pts.append((max(tk, 150.0) + 1.0, pts[-1][1]))
    n = _breakpoints(t, pts)
    gust = ((0.55, rng.uniform(12.0, 20.0), rng.uniform(0.0, 2.0 * math.pi)),
            (0.30, rng.uniform(5.0, 9.0), rng.uniform(0.0, 2.0 * math.pi)),
            (0.15, rng.uniform(2.0, 4.0), rng.uniform(0.0, 2.0 * math.pi)))
    speed = 2.0 + sum(a * np.sin(2.0 * math.pi * t / p + ph) for a, p, ph in gust)
    direction = (345.0 + 35.0 * np.sin(2.0 * math.pi * t / rng.uniform(110.0, 160.0)
                                       + rng.uniform(0.0, 2.0 * math.pi))) % 360.0
    specs["berthing"] = (_approach(0.3), t, delta, n, speed, direction, None)
    return specs


def write_trial(path, name, t, states, delta, n, wind_speed, wind_dir):
    with open(path, "w") as fh:
        fh.write("# ship: %s\n" % SHIP_ID)
        fh.write("# source: bench/esso_osaka_scipy.py (independent numpy implementation of "
                 "docs/harbour.md)\n")
        fh.write("# run: %s\n" % name)
        fh.write("# integrator: scipy DOP853 rtol %g atol %g*[U0,U0,U0/L,L,L,1] per 0.1 s sample, "
                 "inputs linear between samples\n" % (REF_RTOL, REF_ATOL_FACTOR))
        fh.write("t_s,x_m,y_m,psi_deg,u_mps,v_mps,r_degps,delta_deg,n_rps,wind_true_mps,"
                 "wind_true_dir_deg\n")
        for k in range(len(t)):
            u, v, r, x, y, psi = states[k]
            vals = (x, y, math.degrees(psi), u, v, math.degrees(r), delta[k], n[k],
                    wind_speed[k], wind_dir[k])
            fh.write("%.1f," % t[k] + ",".join(repr(float(q)) for q in vals) + "\n")


def cmd_generate(outdir, check=True):
    os.makedirs(outdir, exist_ok=True)
    print("steady approach speed at n = %g rps: U0 = %.10f m/s" % (N_APPROACH, U0))
    summary = {}
    for name, (s0, t, delta, n, ws, wd, ctrl) in run_specs().items():
        t_start = time.perf_counter()
        states, delta_used, nfev = run_tables(s0, delta, n, ws, wd, ctrl)
        wall = time.perf_counter() - t_start
        path = os.path.join(outdir, name + ".csv")
        write_trial(path, name, t, states, delta_used, n, ws, wd)
        u = states[:, 0]
        info = {"rows": len(t), "nfev": nfev, "wall_s": round(wall, 2),
                "u_min": float(u.min()), "u_max": float(u.max()),
                "psi_end_deg": float(math.degrees(states[-1, 5])),
                "x_end": float(states[-1, 3]), "y_end": float(states[-1, 4]),
                "max_abs_drift_deg": float(np.degrees(np.max(np.abs(
                    np.arctan2(-states[:, 1], states[:, 0])))))}
        if check:
            # Convergence: both tolerances halved; independent scheme: RK4, 10 steps per sample.
            # The delta table actually used is replayed (the zigzag's switching times held).
            for label, kw in (("halved_tol", {"rtol": REF_RTOL / 2,
                                              "atol_factor": REF_ATOL_FACTOR / 2}),
                              ("rk4_10", {"method": "RK4"})):
                st2, _, _ = run_tables(s0, delta_used, n, ws, wd, None, **kw)
                dpos = np.max(np.hypot(st2[:, 3] - states[:, 3], st2[:, 4] - states[:, 4]))
                dpsi = np.max(np.abs(np.degrees(st2[:, 5] - states[:, 5])))
                info[label + "_max_dpos_m"] = float(dpos)
                info[label + "_max_dpsi_deg"] = float(dpsi)
        summary[name] = info
        print("%-20s %s" % (name, json.dumps(info)))
        sys.stdout.flush()
    return summary


# --------------------------------------------------------------------------------------------
# Campaign: nine noisy free-running records with an unmodelled rudder offset (``campaign``)
# --------------------------------------------------------------------------------------------
CAMPAIGN_OFFSET_DEG = 1.0          # actual rudder = recorded rudder + this (a rudder zero offset)
CAMPAIGN_RATE_DEGPS = 20.0         # rudder rate of the model (rudder_rate_max_degps of the ship)
CAMPAIGN_EXECUTE_S = 5.0           # steady approach before the execute
CAMPAIGN_AR1 = 0.95                # AR(1) correlation between 0.1 s samples
# Marginal standard deviations of the AR(1) noise, in the file's units (m, deg, m/s, deg/s).
CAMPAIGN_SIGMA = {"x": 0.05, "y": 0.05, "psi": 0.3, "u": 0.005, "v": 0.005, "r": 0.1}
CAMPAIGN_SEED = 20260622
CAMPAIGN_RTOL = 1e-10              # DOP853 per 0.1 s sample (far below the noise)
CAMPAIGN_ATOL_FACTOR = 1e-11

# name, kind, rudder angle A (deg, signed: + = starboard first), check heading (zigzag), n (rps),
# duration (s). All ahead at constant revolutions (n = 8..10 rps).
CAMPAIGN_RECORDS = (
    ("turn+35", "turn", 35.0, None, 8.0, 125.0),
    ("turn-35", "turn", -35.0, None, 9.5, 125.0),
    ("turn+20", "turn", 20.0, None, 9.0, 125.0),
    ("turn-20", "turn", -20.0, None, 8.5, 125.0),
    ("zigzag+10", "zigzag", 10.0, 10.0, 10.0, 150.0),
    ("zigzag-10", "zigzag", -10.0, 10.0, 8.0, 150.0),
    ("zigzag+20", "zigzag", 20.0, 20.0, 9.0, 150.0),
    ("zigzag-20", "zigzag", -20.0, 20.0, 10.0, 125.0),
    ("random", "random", 25.0, None, 8.5, 150.0),
)


def _random_rudder_commands(t, rng, amplitude):
    """Pseudo-random helm orders: levels uniform in [-amplitude, amplitude] deg (rounded to 0.5 deg),
    each held 4-12 s, the first order at the execute; 0 before."""
    cmd = np.zeros_like(t)
    tk = CAMPAIGN_EXECUTE_S
    while tk < t[-1]:
        hold = rng.uniform(4.0, 12.0)
        level = round(2.0 * rng.uniform(-amplitude, amplitude)) / 2.0
        cmd[(t > tk - 1e-9) & (t < tk + hold - 1e-9)] = level
        tk = round(tk + hold, 1)
    return cmd


def campaign_spec(name, kind, angle, check, n_rps, duration, rng):
    """(t, n table, controller, info) of one record. The controller is the helm: a commanded rudder
    (turn: 0 -> angle at the execute; zigzag: +-angle switched when the simulated heading change from
    the execute reaches the check; random: the order table), followed by the rudder at the rate
    CAMPAIGN_RATE_DEGPS. It writes the ACTUAL rudder (recorded + CAMPAIGN_OFFSET_DEG) of sample k + 1
    from the state at sample k, so the inputs between samples are linear (a rate-limited ramp)."""
    t = _times(duration)
    n = np.full_like(t, n_rps)
    k_exec = int(round(CAMPAIGN_EXECUTE_S / DT))
    step = CAMPAIGN_RATE_DEGPS * DT
    info = {"kind": kind, "n_rps": n_rps, "duration_s": duration,
            "execute_time_s": CAMPAIGN_EXECUTE_S, "rudder_deg": angle}
    orders = _random_rudder_commands(t, rng, angle) if kind == "random" else None
    state = {"cmd": 0.0, "psi_exec": None, "switches": []}

    def controller(k, s, delta_act):
        psi = math.degrees(s[5])
        if k == k_exec:
            state["psi_exec"] = psi
        if kind == "random":
            state["cmd"] = orders[k]
        elif k >= k_exec:
            if kind == "turn":
                state["cmd"] = angle
            else:                                   # zigzag
                dpsi = psi - state["psi_exec"]
                if k == k_exec:
                    state["cmd"] = angle
                elif state["cmd"] > 0.0 and dpsi >= check:
                    state["cmd"] = -abs(angle)
                    state["switches"].append(round(k * DT, 1))
                elif state["cmd"] < 0.0 and dpsi <= -check:
                    state["cmd"] = abs(angle)
                    state["switches"].append(round(k * DT, 1))
        recorded = delta_act[k] - CAMPAIGN_OFFSET_DEG
        recorded += min(max(state["cmd"] - recorded, -step), step)
        delta_act[k + 1] = recorded + CAMPAIGN_OFFSET_DEG

    if kind == "turn":
        info["manoeuvre"] = "turn:%g" % angle
    elif kind == "zigzag":
        info["manoeuvre"] = "zigzag:%g/%g" % (angle, check)
    else:
        info["manoeuvre"] = None
        info["orders"] = "levels uniform in +-%g deg held 4-12 s" % angle
    return t, n, controller, state, info


def ar1_noise(rng, size, sigma, phi=CAMPAIGN_AR1):
    """Stationary AR(1) series of marginal standard deviation sigma: e_0 ~ N(0, sigma^2),
    e_k = phi e_(k-1) + sqrt(1 - phi^2) sigma w_k."""
    w = rng.standard_normal(size)
    e = np.empty(size)
    e[0] = sigma * w[0]
    c = math.sqrt(1.0 - phi * phi) * sigma
    for k in range(1, size):
        e[k] = phi * e[k - 1] + c * w[k]
    return e


def write_campaign_trial(path, name, info, t, meas, delta_rec, n):
    with open(path, "w") as fh:
        fh.write("# ship: %s\n" % SHIP_ID)
        fh.write("# source: bench/esso_osaka_scipy.py campaign: SYNTHETIC record of the harbour MMG model "
                 "(docs/harbour.md, coefficients/esso-osaka.xml), not measured data\n")
        fh.write("# run: %s, n = %g rps constant, steady approach at u = %.6f m/s\n"
                 % (name, info["n_rps"], info["u_approach_mps"]))
        fh.write("# unmodelled: actual rudder = delta_deg + %.1f deg (a rudder zero offset the file does "
                 "not show)\n" % CAMPAIGN_OFFSET_DEG)
        fh.write("# noise: AR(1) correlation %.2f per 0.1 s, sigma x=%g,y=%g m, psi=%g deg, u=%g,v=%g "
                 "m/s, r=%g deg/s; delta_deg and n_rps exact\n"
                 % ((CAMPAIGN_AR1,) + tuple(CAMPAIGN_SIGMA[c] for c in ("x", "y", "psi", "u", "v", "r"))))
        fh.write("# integrator: scipy DOP853 rtol %g atol %g*[U0,U0,U0/L,L,L,1] per 0.1 s sample, "
                 "inputs linear between samples; calm air (the air of the ship's own motion acts)\n"
                 % (CAMPAIGN_RTOL, CAMPAIGN_ATOL_FACTOR))
        if info["manoeuvre"]:
            fh.write("# manoeuvre: %s\n" % info["manoeuvre"])
        fh.write("# execute_time_s: %.1f\n" % info["execute_time_s"])
        fh.write("t_s,x_m,y_m,psi_deg,u_mps,v_mps,r_degps,delta_deg,n_rps\n")
        for k in range(len(t)):
            x, y, psi, u, v, r = meas[k]
            fh.write("%.1f,%.6f,%.6f,%.5f,%.6f,%.6f,%.5f,%.2f,%g\n"
                     % (t[k], x, y, psi, u, v, r, delta_rec[k], n[k]))


def cmd_campaign(outdir):
    os.makedirs(outdir, exist_ok=True)
    summary = {"generator": "bench/esso_osaka_scipy.py campaign", "ship": SHIP_ID,
               "model": "harbour MMG (docs/harbour.md), Esso Osaka 3 m EFD set",
               "rudder_offset_deg": CAMPAIGN_OFFSET_DEG, "rudder_rate_degps": CAMPAIGN_RATE_DEGPS,
               "noise": {"kind": "AR(1)", "correlation_per_sample": CAMPAIGN_AR1, "sample_s": DT,
                         "sigma": CAMPAIGN_SIGMA},
               "seed": CAMPAIGN_SEED, "records": {}}
    for index, (name, kind, angle, check, n_rps, duration) in enumerate(CAMPAIGN_RECORDS):
        rng = np.random.default_rng([CAMPAIGN_SEED, index])
        t, n, controller, helm, info = campaign_spec(name, kind, angle, check, n_rps, duration, rng)
        u0 = steady_speed(n_rps)
        info["u_approach_mps"] = u0
        delta_act = np.full_like(t, CAMPAIGN_OFFSET_DEG)
        z = np.zeros_like(t)
        t_start = time.perf_counter()
        states, delta_act, nfev = run_tables(np.array([u0, 0.0, 0.0, 0.0, 0.0, 0.0]), delta_act, n,
                                             z, z.copy(), controller, rtol=CAMPAIGN_RTOL,
                                             atol_factor=CAMPAIGN_ATOL_FACTOR)
        wall = time.perf_counter() - t_start
        delta_rec = delta_act - CAMPAIGN_OFFSET_DEG
        truth = np.column_stack((states[:, 3], states[:, 4], np.degrees(states[:, 5]),
                                 states[:, 0], states[:, 1], np.degrees(states[:, 2])))
        noise = np.column_stack([ar1_noise(rng, len(t), CAMPAIGN_SIGMA[c])
                                 for c in ("x", "y", "psi", "u", "v", "r")])
        write_campaign_trial(os.path.join(outdir, name + ".csv"), name, info, t, truth + noise,
                             delta_rec, n)
        u = states[:, 0]
        psi_exec = truth[int(round(CAMPAIGN_EXECUTE_S / DT)), 2]
        info.update({
            "rows": len(t), "nfev": nfev,
            "u_min_mps": float(u.min()), "u_end_mps": float(u[-1]),
            "heading_at_execute_deg": float(psi_exec),
            "heading_end_deg": float(truth[-1, 2]),
            "max_abs_drift_deg": float(np.degrees(np.max(np.abs(np.arctan2(-states[:, 1], u))))),
            "max_abs_yaw_rate_degps": float(np.max(np.abs(truth[:, 5]))),
            "recorded_rudder_range_deg": [float(delta_rec.min()), float(delta_rec.max())],
            "noise_rms": {c: float(np.sqrt(np.mean(noise[:, i] ** 2)))
                          for i, c in enumerate(("x", "y", "psi", "u", "v", "r"))},
        })
        if kind == "zigzag":
            info["switch_times_s"] = helm["switches"]
            dpsi = truth[:, 2] - psi_exec
            sw = [int(round(s / DT)) for s in helm["switches"]] + [len(t) - 1]
            peaks = []
            for a, b in zip(sw[:-1], sw[1:]):
                seg = dpsi[a:b + 1]
                peaks.append(float(seg.max() if dpsi[a] > 0 else seg.min()))
            info["overshoots_deg"] = [round(abs(p) - check, 3) for p in peaks]
        summary["records"][name] = info
        print("%-10s %s (%.1f s)" % (name, json.dumps({k: info[k] for k in info if k != "noise_rms"}), wall))
        sys.stdout.flush()
    with open(os.path.join(outdir, "campaign.json"), "w") as fh:
        json.dump(summary, fh, indent=2)
        fh.write("\n")
    return summary


# --------------------------------------------------------------------------------------------
# Timing and crash-stop characteristics
# --------------------------------------------------------------------------------------------
def _timed(fun, y0, t_end, repeat):
    sol = solve_ivp(fun, (0.0, t_end), y0, method="RK45", rtol=TIME_RTOL,
                    atol=TIME_ATOL_FACTOR * STATE_SCALE)
    if not sol.success:
        sys.exit("integration failed: " + sol.message)
    best = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        solve_ivp(fun, (0.0, t_end), y0, method="RK45", rtol=TIME_RTOL,
                  atol=TIME_ATOL_FACTOR * STATE_SCALE)
        best = min(best, time.perf_counter() - t0)
    return {"ms_per_run": round(best * 1e3, 3), "rhs_evaluations": int(sol.nfev),
            "steps": int(sol.t.size - 1), "final_state": [float(q) for q in sol.y[:, -1]]}


def crash_stop_characteristics(method="DOP853", rtol=REF_RTOL, atol_factor=REF_ATOL_FACTOR,
                               t_max=120.0):
    """Constant n = -8 rps from t = 0 at the steady approach (rudder 0, U_T = 0): stop = first time
    u <= 0.01 U0. Head reach = x0 then (along the initial course), track reach = path length until
    then, lateral deviation = max |y0| until then. Path length is integrated as a 7th state."""
    inputs = constant_inputs(0.0, -N_APPROACH)

    def rhs7(t, s):
        d = f(t, s[:6], inputs)
        d.append(math.hypot(s[0], s[1]))
        return d

    def stopped(t, s):
        return s[0] - 0.01 * U0
    stopped.terminal, stopped.direction = True, -1.0

    def lateral_extremum(t, s):
        return s[0] * math.sin(s[5]) + s[1] * math.cos(s[5])        # dy0/dt

    atol = atol_factor * np.append(STATE_SCALE, L)
    sol = solve_ivp(rhs7, (0.0, t_max), np.append(_approach(), 0.0), method=method, rtol=rtol,
                    atol=atol, events=(stopped, lateral_extremum))
    if len(sol.t_events[0]) == 0:
        sys.exit("crash stop: u did not fall to 1 % of U0 within %g s" % t_max)
    s_stop = sol.y_events[0][0]
    ys = [abs(y[4]) for y in sol.y_events[1]] + [abs(s_stop[4])]
    return {"time_to_stop_s": float(sol.t_events[0][0]), "head_reach_m": float(s_stop[3]),
            "track_reach_m": float(s_stop[6]), "lateral_deviation_m": float(max(ys)),
            "heading_at_stop_deg": float(math.degrees(s_stop[5])),
            "head_reach_L": float(s_stop[3] / L)}


def cmd_time(repeat):
    turn_in = constant_inputs(35.0, N_APPROACH)
    crash_in = constant_inputs(0.0, -N_APPROACH)
    result = {
        "model": "harbour MMG, Esso Osaka 3 m (docs/harbour.md)",
        "python": sys.version.split()[0], "numpy": np.__version__, "scipy": scipy.__version__,
        "integrator": "solve_ivp RK45 rtol 1e-6 atol 1e-6*[U0,U0,U0/L,L,L,1]",
        "repeat": repeat, "timing": "best of repeat",
        "steady_approach_speed_mps": U0, "n_rps": N_APPROACH,
        "turn35_120s": _timed(lambda t, s: f(t, s, turn_in), _approach(), 120.0, repeat),
        "crashstop_120s": _timed(lambda t, s: f(t, s, crash_in), _approach(), 120.0, repeat),
        "crash_stop_characteristics": crash_stop_characteristics(),
        "crash_stop_characteristics_rk45": crash_stop_characteristics(
            "RK45", TIME_RTOL, TIME_ATOL_FACTOR),
    }
    print(json.dumps(result, indent=2))
    return result


# --------------------------------------------------------------------------------------------
# Self-check
# --------------------------------------------------------------------------------------------
def cmd_selfcheck():
    results = []

    def check(name, ok, detail):
        results.append(ok)
        print("%s  %-48s %s" % ("PASS" if ok else "FAIL", name, detail))

    # (i) Closed-form cross-flow integrals against 10000-panel Simpson, relative to the scale
    # int w^2 dxi (int w^2 |xi| dxi for the moment).
    rng = np.random.default_rng(1)
    cases = [(rng.uniform(-0.6, 0.6), rng.uniform(-0.3, 0.3)) for _ in range(300)]
    cases += [(rng.uniform(-0.6, 0.6), rng.uniform(-0.3, 0.3) * 10.0 ** rng.uniform(-9, -1))
              for _ in range(200)]                      # small C r: Gauss-Legendre branch
    cases += [(0.3, 0.0), (0.0, 0.1), (-0.2, 0.0), (0.0, -0.05), (0.0, 0.0), (1e-8, 0.2),
              (0.1, 0.1 / (CRY * 0.5 * L)), (0.1, -0.1 / (CRN * 0.5 * L))]
    worst = 0.0
    xi = np.linspace(-0.5 * L, 0.5 * L, 2001)
    for v, r in cases:
        iy, i_n = cross_flow_integrals(v, r)
        by, bn = cross_flow_integrals_bruteforce(v, r)
        sy = np.trapz((v + CRY * r * xi) ** 2, xi)
        sn = np.trapz((v + CRN * r * xi) ** 2 * np.abs(xi), xi)
        for exact, brute, scale in ((iy, by, sy), (i_n, bn, sn)):
            if scale > 0.0:
                worst = max(worst, abs(exact - brute) / scale)
            elif exact != 0.0 or abs(brute) > 1e-300:
                worst = math.inf
    check("cross-flow closed form vs 10000-panel Simpson", worst < 1e-9,
          "%d (v, r) cases, worst |diff|/scale = %.2e (limit 1e-9)" % (len(cases), worst))
    # Where the closed form is used (|v_m| <= 10 |C r| L/2) it agrees with the Gauss-Legendre
    # pieces to round-off, relative to the value itself (so also at the branch switch).
    worst_gl = 0.0
    for _ in range(2000):
        v = rng.uniform(-0.6, 0.6)
        a = abs(v) / rng.uniform(0.01, CLOSED_FORM_MAX_RATIO) * rng.choice((-1.0, 1.0))
        for mom in (False, True):
            c = a / (0.5 * L)
            ref = _gauss_pieces(v, c, mom)
            worst_gl = max(worst_gl, abs(cross_flow_integral(v, c, mom) - ref) / abs(ref))
    check("closed form vs Gauss-Legendre pieces (ratio <= 10)", worst_gl < 1e-12,
          "2000 (v, C r) cases, worst relative |diff| = %.2e (limit 1e-12)" % worst_gl)

    # Fujiwara regression.
    check("Fujiwara regression reproduces wind_X0..N3", WIND_REGRESSION_ERROR < 1e-9,
          "max |diff| = %.2e" % WIND_REGRESSION_ERROR)

    # (ii) Direction facts of docs/harbour.md.
    sol = solve_ivp(f, (0.0, 10.0), _approach(0.4), method="DOP853", rtol=1e-11,
                    atol=1e-12 * STATE_SCALE, args=(constant_inputs(35.0, 8.0),))
    dpsi = math.degrees(sol.y[5, -1])
    check("+35 deg, n = 8, 0.4 m/s: heading +10.4 deg in 10 s", abs(dpsi - 10.4) < 0.05,
          "psi(10 s) = %+.4f deg" % dpsi)
    cx0 = forces(0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, parts=True)["C_X"]
    check("head wind C_X(0) = -0.728", abs(cx0 - (-0.728)) < 5e-4, "C_X(0) = %.6f" % cx0)
    p90 = forces(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0, math.radians(90.0), parts=True)
    check("wind from starboard C_Y(90 deg) = -1.041",
          abs(p90["C_Y"] - (-1.041)) < 5e-4 and abs(math.degrees(p90["gamma_A"]) - 90.0) < 1e-9,
          "gamma_A = %.6f deg, C_Y = %.6f, Y_A = %.4f N" % (math.degrees(p90["gamma_A"]),
                                                             p90["C_Y"], p90["wind"][1]))
    sol = solve_ivp(f, (0.0, 10.0), np.zeros(6), method="DOP853", rtol=1e-11,
                    atol=1e-12 * STATE_SCALE, args=(constant_inputs(0.0, 0.0, 2.0, 90.0),))
    y10 = sol.y[4, -1]
    check("2 m/s beam wind, ship at rest: 0.13 m to port in 10 s", abs(y10 - (-0.13)) < 0.005,
          "y0(10 s) = %+.5f m, x0 = %+.5f m, psi = %+.4f deg"
          % (y10, sol.y[3, -1], math.degrees(sol.y[5, -1])))
    cont = C1 + C2 * C3
    check("astern thrust continuity c1 + c2 c3 ~ c0", abs(cont - C0) < 1e-3,
          "c1 + c2 c3 = %.5f, c0 = %.5f" % (cont, C0))
    xp0 = forces(0.3, 0.02, 0.01, 0.0, 0.1, 0.0, 0.0, 0.0, parts=True)["prop"]
    check("n = 0: exactly zero thrust", xp0 == (0.0, 0.0, 0.0), "X_P, Y_P, N_P = %r" % (xp0,))
    ok = all(results)
    print("selfcheck: %s (%d/%d)" % ("PASS" if ok else "FAIL", sum(results), len(results)))
    return ok


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="cmd", required=True)
    g = sub.add_parser("generate", help="write the six reference runs into OUTDIR")
    g.add_argument("outdir")
    g.add_argument("--no-check", action="store_true",
                   help="skip the halved-tolerance and RK4 re-runs")
    tm = sub.add_parser("time", help="RK45 timings and crash-stop characteristics (JSON)")
    tm.add_argument("--repeat", type=int, default=10, help="timed runs, best taken (default 10)")
    sub.add_parser("selfcheck", help="closed-form integrals and direction facts")
    c = sub.add_parser("campaign", help="write the nine noisy campaign records (rudder offset, AR(1) "
                                        "noise) and campaign.json into OUTDIR")
    c.add_argument("outdir")
    args = parser.parse_args()
    if args.cmd == "generate":
        cmd_generate(args.outdir, check=not args.no_check)
    elif args.cmd == "campaign":
        cmd_campaign(args.outdir)
    elif args.cmd == "time":
        if args.repeat < 1:
            parser.error("--repeat must be >= 1")
        cmd_time(args.repeat)
    else:
        sys.exit(0 if cmd_selfcheck() else 1)


if __name__ == "__main__":
    main()
