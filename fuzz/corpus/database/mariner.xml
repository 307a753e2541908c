<?xml version="1.0" encoding="UTF-8"?>
<!-- Mariner class cargo ship. Built from the derivatives of Chislett & Strom-Tejsen (1965), as tabulated in the MSS mariner.m (see docs/database.md). -->
<shipfit_database version="1">
  <ship id="mariner" name="Mariner class cargo ship (Chislett and Strom-Tejsen 1965)">
    <source>Chislett, M.S. and Strom-Tejsen, J. (1965), Planar motion mechanism tests and full-scale steering and manoeuvring predictions for a Mariner class vessel, Hydro- and Aerodynamics Laboratory, Lyngby, Denmark; as tabulated in the MSS toolbox model mariner.m (T.I. Fossen)</source>
    <particulars>
      <particular name="L" value="160.93" unit="m"/>
      <particular name="U0" value="7.7175" unit="m/s"/>
      <particular name="m_prime" value="798e-5" unit="-"/>
      <particular name="Iz_prime" value="39.2e-5" unit="-"/>
      <particular name="xG_prime" value="-0.023" unit="-"/>
      <particular name="rudder_max_deg" value="40" unit="deg"/>
      <particular name="rudder_rate_max_degps" value="5" unit="deg/s"/>
      <particular name="rudder_time_constant" value="1" unit="s"/>
    </particulars>
    <coefficient_set name="chislett1965-nonlinear" model="nonlinear" normalisation="instantaneous" rigid_body="folded" rudder_sign="port">
      <citation>Chislett, M.S. and Strom-Tejsen, J. (1965), Planar motion mechanism tests and full-scale steering and manoeuvring predictions for a Mariner class vessel, Hydro- and Aerodynamics Laboratory, Lyngby, Denmark; as tabulated in the MSS toolbox model mariner.m (T.I. Fossen)</citation>
      <coefficient name="Xudot" value="-42e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yvdot" value="-748e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nvdot" value="4.646e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Xu" value="-184e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yrdot" value="-9.354e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nrdot" value="-43.8e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Xuu" value="-110e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yv" value="-1160e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nv" value="-264e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Xuuu" value="-215e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yr" value="-499e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nr" value="-166e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Xvv" value="-899e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yvvv" value="-8078e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nvvv" value="1636e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Xrr" value="18e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yvvr" value="15356e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nvvr" value="-5483e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Xdd" value="-95e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yvu" value="-1160e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nvu" value="-264e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Xudd" value="-190e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yru" value="-499e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nru" value="-166e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Xrv" value="798e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yd" value="278e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nd" value="-139e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Xvd" value="93e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yddd" value="-90e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nddd" value="45e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Xuvd" value="93e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yud" value="556e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nud" value="-278e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yuud" value="278e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nuud" value="-139e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yvdd" value="-4e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nvdd" value="13e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yvvd" value="1190e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nvvd" value="-489e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Y0" value="-4e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="N0" value="3e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Y0u" value="-8e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="N0u" value="6e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Y0uu" value="-4e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="N0uu" value="3e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
    </coefficient_set>
    <coefficient_set name="chislett1965-linear" model="linear" normalisation="instantaneous" rigid_body="folded" rudder_sign="port">
      <citation>Chislett, M.S. and Strom-Tejsen, J. (1965), Planar motion mechanism tests and full-scale steering and manoeuvring predictions for a Mariner class vessel, Hydro- and Aerodynamics Laboratory, Lyngby, Denmark; as tabulated in the MSS toolbox model mariner.m (T.I. Fossen). Linear subset of the same tests.</citation>
      <coefficient name="Xudot" value="-42e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yvdot" value="-748e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yrdot" value="-9.354e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nvdot" value="4.646e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nrdot" value="-43.8e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Xu" value="-184e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yv" value="-1160e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yr" value="-499e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Yd" value="278e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nv" value="-264e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nr" value="-166e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
      <coefficient name="Nd" value="-139e-5" provenance="published" source="Chislett and Strom-Tejsen 1965"/>
    </coefficient_set>
  </ship>
</shipfit_database>
