<?xml version="1.0" encoding="UTF-8"?>
<!-- Esso Osaka 3 m model: its particulars only and an empty standard MMG set (model="mmg"), the start
     of the SYNTHETIC campaign of trials/esso-campaign (README.md there). `shipfit fill` estimates every
     MMG coefficient from these particulars (docs/filling.md, "MMG sets"): the result,
     esso-mmg-filled.xml, is a model of a DIFFERENT structure than the harbour model that made the
     records (coefficients/esso-osaka.xml, docs/harbour.md). Written by trials/esso-campaign/regenerate.sh. -->
<shipfit_database version="1">
  <ship id="esso-osaka-3m-mmg" name="Esso Osaka 3 m free-running model, particulars only (standard MMG start)">
    <source>Particulars as coefficients/esso-osaka.xml (Miyauchi et al. 2022, mmg-1p1r-simulator principal_particulars.csv; CC BY-NC 4.0 data). CB = displacement / (L B T) = 0.2450911014 / (3.0 x 0.48925 x 0.20114); H_R = sqrt(A_R Lambda) = sqrt(0.01063 x 1.539); k_zz left to the MMG default 0.25 L. The propeller's blade-area ratio and blade number are not given (fill assumes them).</source>
    <particulars>
      <particular name="L" value="3.0" unit="m"/>
      <particular name="B" value="0.48925" unit="m"/>
      <particular name="T" value="0.20114" unit="m"/>
      <particular name="displacement" value="0.2450911014" unit="m^3"/>
      <particular name="CB" value="0.830189" unit="-"/>
      <particular name="xG" value="0.09357" unit="m"/>
      <particular name="U0" value="0.3163" unit="m/s"/>
      <particular name="rho" value="998" unit="kg/m^3"/>
      <particular name="D_P" value="0.084" unit="m"/>
      <particular name="P_D" value="0.7151" unit="-"/>
      <particular name="H_R" value="0.127905" unit="m"/>
      <particular name="A_R" value="0.01063" unit="m^2"/>
      <particular name="rudder_aspect_ratio" value="1.539" unit="-"/>
      <particular name="rudder_max_deg" value="35" unit="deg"/>
      <particular name="rudder_rate_max_degps" value="20" unit="deg/s"/>
      <particular name="rudder_time_constant" value="0" unit="s"/>
      <particular name="rho_air" value="1.225" unit="kg/m^3"/>
      <particular name="A_T" value="0.13544" unit="m^2"/>
      <particular name="A_L" value="0.52038" unit="m^2"/>
    </particulars>
    <coefficient_set name="filled" model="mmg">
      <coefficient name="R0" value="0.0246261" provenance="estimated" source="ITTC-1957 friction line x form factor of Holtrop &amp; Mennen (1982) x Denny-Mumford wetted surface, no wave resistance or correlation allowance [ittc1957:R0] R0' = (1 + k1) C_F S/(L d); C_P = C_B/C_M (Kerlen), lcb = 0 assumed; Rn = 7.974e+05, C_F = 0.00493, 1 + k1 = 1.3439, S/(L d) = 3.7193"/>
      <coefficient name="Xvv" value="-0.0243015" provenance="estimated" source="Yoshimura &amp; Masumoto (2012), MARSIM [yoshimura2012:Xvv] X'vv = 1.15 C_B/(L/B) - 0.18"/>
      <coefficient name="Xvr" value="0.0489539" provenance="estimated" source="Yoshimura &amp; Masumoto (2012), MARSIM [yoshimura2012:Xvr] X'vr - m'y = -1.91 C_B/(L/B) + 0.08, m'y of Zhou et al. (1983)"/>
      <coefficient name="Xrr" value="-0.00350815" provenance="estimated" source="Yoshimura &amp; Masumoto (2012), MARSIM [yoshimura2012:Xrr] X'rr = -0.085 C_B/(L/B) + 0.008"/>
      <coefficient name="Xvvvv" value="0.195595" provenance="estimated" source="Yoshimura &amp; Masumoto (2012), MARSIM [yoshimura2012:Xvvvv] X'vvvv = -6.68 C_B/(L/B) + 1.1"/>
      <coefficient name="Yv" value="-0.400179" provenance="estimated" source="Kijima et al. (1990), J. SNAJ 168, with trim correction (1 + b tau'), tau' = 0.0000 [kijima1990:Yv] Y'v = -(pi k/2 + 1.4 C_B B/L)(1 + b tau'), k = 2d/L, b = 25 C_B B/L - 2.25"/>
      <coefficient name="Yr" value="0.0891261" provenance="estimated" source="Kijima et al. (1990), J. SNAJ 168, with trim correction (1 + b tau'), tau' = 0.0000 [kijima1990:Yr] Y'r - (m' + m'x) = -1.5 C_B B/L (1 + b tau'), b = 571 x^2 - 81 x + 2.1, x = d(1-C_B)/B; converted to the pure hull derivative with m' = 2 C_B B/L and m'x of Zhou et al. (1983)"/>
      <coefficient name="Yvvv" value="-1.57391" provenance="estimated" source="Kijima et al. (1990), J. SNAJ 168, non-linear terms, even keel [kijima1990:Yvvv] Y'vvv = -(7/3) Y'bb, Y'bb = 2.5 d(1 - C_B)/B + 0.5 = 0.67453 (7/3: least-squares cubic of |v'|v' on |v'| &lt;= 0.5)"/>
      <coefficient name="Yvvr" value="-0.13804" provenance="estimated" source="Kijima et al. (1990), J. SNAJ 168, non-linear terms, even keel [kijima1990:Yvvr] Y'vvr = Y'bbr = 1.5 C_B d/B - 0.65"/>
      <coefficient name="Yvrr" value="-0.415385" provenance="estimated" source="Kijima et al. (1990), J. SNAJ 168, non-linear terms, even keel [kijima1990:Yvrr] Y'vrr = -Y'brr, Y'brr = 5.95 d(1 - C_B)/B"/>
      <coefficient name="Yrrr" value="0.0549128" provenance="estimated" source="Kijima et al. (1990), J. SNAJ 168, non-linear terms, even keel [kijima1990:Yrrr] Y'rrr = (7/6) Y'rr, Y'rr = 0.343 C_B d/B - 0.07 = 0.04707 (7/6: least-squares cubic of |r'|r' on |r'| &lt;= 1)"/>
      <coefficient name="Nv" value="-0.134093" provenance="estimated" source="Kijima et al. (1990), J. SNAJ 168, with trim correction (1 + b tau'), tau' = 0.0000 [kijima1990:Nv] N'v = -k (1 - tau')"/>
      <coefficient name="Nr" value="-0.0544294" provenance="estimated" source="Kijima et al. (1990), J. SNAJ 168, with trim correction (1 + b tau'), tau' = 0.0000 [kijima1990:Nr] N'r = -(0.54 k - k^2)(1 + b tau'), b = 34 C_B B/L - 3.4"/>
      <coefficient name="Nvvv" value="0.00238009" provenance="estimated" source="Kijima et al. (1990), J. SNAJ 168, non-linear terms, even keel [kijima1990:Nvvv] N'vvv = -(7/3) N'bb, N'bb = -0.96 d(1 - C_B)/B + 0.066 = -0.00102 (7/3: least-squares cubic of |v'|v' on |v'| &lt;= 0.5)"/>
      <coefficient name="Nvvr" value="-0.162825" provenance="estimated" source="Kijima et al. (1990), J. SNAJ 168, non-linear terms, even keel [kijima1990:Nvvr] N'vvr = N'bbr = -(57.5 (C_B B/L)^2 - 18.4 C_B B/L + 1.6)"/>
      <coefficient name="Nvrr" value="0.120653" provenance="estimated" source="Kijima et al. (1990), J. SNAJ 168, non-linear terms, even keel [kijima1990:Nvrr] N'vrr = -N'brr, N'brr = -(0.5 C_B d/B - 0.05)"/>
      <coefficient name="Nrrr" value="-0.0260225" provenance="estimated" source="Kijima et al. (1990), J. SNAJ 168, non-linear terms, even keel [kijima1990:Nrrr] N'rrr = (7/6) N'rr, N'rr = 0.5 C_B B/L - 0.09 = -0.02231 (7/6: least-squares cubic of |r'|r' on |r'| &lt;= 1)"/>
      <coefficient name="mx" value="0.021431" provenance="estimated" source="Zhou, Sheng &amp; Feng (1983), Ship Engineering 1983(6), regression of Motora's charts [zhou1983:mx] m_x/m = 0.01(0.398 + 11.97 C_B(1 + 3.73 d/B) - 2.89 C_B L/B(1 + 1.13 d/B) + 0.175 C_B (L/B)^2 (1 + 0.541 d/B) - 1.107 L/B d/B) = 0.07915; m'x = (m_x/m) m', m' = 2 C_B B/L"/>
      <coefficient name="my" value="0.227549" provenance="estimated" source="Zhou, Sheng &amp; Feng (1983), Ship Engineering 1983(6), regression of Motora's charts [zhou1983:my] m_y/m = 0.882 - 0.54 C_B(1 - 1.6 d/B) - 0.156(1 - 0.673 C_B) L/B + 0.826 d/B L/B (1 - 0.678 d/B) - 0.638 C_B d/B L/B (1 - 0.669 d/B) = 0.84035; m'y = (m_y/m) m'"/>
      <coefficient name="Jz" value="0.011667" provenance="estimated" source="Zhou, Sheng &amp; Feng (1983), Ship Engineering 1983(6), regression of Motora's charts [zhou1983:Jz] sqrt(J_z/m)/L = 0.01(33 - 76.85 C_B(1 - 0.784 C_B) + 3.43 L/B (1 - 0.63 C_B)) = 0.20757; J'z = m' (sqrt(J_z/m)/L)^2"/>
      <coefficient name="tP" value="0.215792" provenance="estimated" source="Holtrop (1984), ISP 31, single-screw thrust deduction [holtrop1984:tP] t = 0.25014 (B/L)^0.28956 (sqrt(BT)/D)^0.2624 / (1 - C_P + 0.0225 lcb)^0.01762; C_P = C_B/C_M (Kerlen), lcb = 0, C_stern = 0"/>
      <coefficient name="wP0" value="0.365094" provenance="estimated" source="Taylor single-screw wake [taylor:wP0] w_P0 = 0.5 C_B - 0.05"/>
      <coefficient name="k0" value="0.301578" provenance="estimated" source="least-squares quadratic through the Wageningen B-series K_T polynomial of Oosterveld &amp; van Oossanen (1975), Rn = 2e6 [wageningen:KT] B4-55, P/D = 0.715, D_P = 0.084 m; fitted over J = 0..0.7909; typical propeller assumed (not given: AE_A0 = 0.55, blades = 4)"/>
      <coefficient name="k1" value="-0.267484" provenance="estimated" source="least-squares quadratic through the Wageningen B-series K_T polynomial of Oosterveld &amp; van Oossanen (1975), Rn = 2e6 [wageningen:KT] B4-55, P/D = 0.715, D_P = 0.084 m; fitted over J = 0..0.7909; typical propeller assumed (not given: AE_A0 = 0.55, blades = 4)"/>
      <coefficient name="k2" value="-0.146451" provenance="estimated" source="least-squares quadratic through the Wageningen B-series K_T polynomial of Oosterveld &amp; van Oossanen (1975), Rn = 2e6 [wageningen:KT] B4-55, P/D = 0.715, D_P = 0.084 m; fitted over J = 0..0.7909; typical propeller assumed (not given: AE_A0 = 0.55, blades = 4)"/>
      <coefficient name="xP" value="-0.48" provenance="estimated" source="typical single-screw value [typical:xP] x'_P = -0.48 (propeller plane about 0.02 L forward of the aft perpendicular, as for the KVLCC2)"/>
      <coefficient name="tR" value="0.39" provenance="estimated" source="Yoshimura &amp; Masumoto (2012) as listed by Sukas et al. (2019) [yoshimura2012:tR] t_R = 0.39 (database value; Kijima et al. 1990 give 1 - t_R = 0.7382 - 0.0539 C_B + 0.1755 C_B^2)"/>
      <coefficient name="aH" value="0.367529" provenance="estimated" source="Quadvlieg (2013) as listed by Sukas et al. (2019) [quadvlieg2013:aH] a_H = 0.627 C_B - 0.153"/>
      <coefficient name="xH" value="-0.45" provenance="estimated" source="typical single-screw value [typical:xH] x'_H = -0.45 (KVLCC2 -0.464, KCS -0.436 in published MMG sets)"/>
      <coefficient name="xR" value="-0.5" provenance="estimated" source="definition of the MMG standard method [typical:xR] x'_R = -0.5 (rudder stock at the aft perpendicular; Yasukawa &amp; Yoshimura 2015)"/>
      <coefficient name="lR" value="-0.9" provenance="estimated" source="Yoshimura &amp; Masumoto (2012) as listed by Sukas et al. (2019) [yoshimura2012:lR] l'_R = -0.9 (constant)"/>
      <coefficient name="gammaRneg" value="0.418903" provenance="estimated" source="Yoshimura &amp; Masumoto (2012) as listed by Sukas et al. (2019) [yoshimura2012:gammaR] gamma_R = 2.06 C_B B/L + 0.14 (same for both signs of beta_R)"/>
      <coefficient name="gammaRpos" value="0.418903" provenance="estimated" source="Yoshimura &amp; Masumoto (2012) as listed by Sukas et al. (2019) [yoshimura2012:gammaR] gamma_R = 2.06 C_B B/L + 0.14 (same for both signs of beta_R)"/>
      <coefficient name="epsilon" value="1.00351" provenance="estimated" source="Kijima et al. (1990), J. SNAJ 168 [kijima1990:epsilon] epsilon = -156.5 (C_B B/L)^2 + 41.6 C_B B/L - 1.76"/>
      <coefficient name="kappa" value="0.441688" provenance="estimated" source="Yoshimura &amp; Masumoto (2012) as listed by Sukas et al. (2019) [yoshimura2012:kappa] kappa = 0.55 - 0.8 C_B B/L"/>
      <coefficient name="falpha" value="2.48986" provenance="estimated" source="Fujii &amp; Tsuda (1961) [fujii:falpha] f_alpha = 6.13 Lambda / (Lambda + 2.25); Lambda = 1.5390 (given)"/>
      <coefficient name="wind_cx" value="0.724643" provenance="estimated" source="least-squares fit over 0..180 deg of Isherwood (1972), Trans. RINA 115 [isherwood1972:cx] C_X = -c_X cos(gamma_A); defaults: L_oa = L, A_SS = 0.2 A_L, S = L_oa + 2 A_L/L_oa, C = 0.5 L_oa, M = 1"/>
      <coefficient name="wind_cy" value="0.784315" provenance="estimated" source="least-squares fit over 0..180 deg of Isherwood (1972), Trans. RINA 115 [isherwood1972:cy] C_Y = -c_Y sin(gamma_A); defaults: L_oa = L, A_SS = 0.2 A_L, S = L_oa + 2 A_L/L_oa, C = 0.5 L_oa, M = 1"/>
      <coefficient name="wind_cn" value="0.0754484" provenance="estimated" source="least-squares fit over 0..180 deg of Isherwood (1972), Trans. RINA 115 [isherwood1972:cn] C_N = -c_N sin(2 gamma_A), moment arm converted from L_oa to L; defaults: L_oa = L, A_SS = 0.2 A_L, S = L_oa + 2 A_L/L_oa, C = 0.5 L_oa, M = 1"/>
    </coefficient_set>
  </ship>
</shipfit_database>
