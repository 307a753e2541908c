<?xml version="1.0" encoding="UTF-8"?>
<!-- The Mariner study of the README, run with shipfit report, giving the option study the value
     trials/mariner-study.xml and the option out the value report.html (README.md, docs/report.md).
     Paths are relative to this file's folder (docs/report.md). The trials are SYNTHETIC: simulated by
     shipfit from a perturbed Mariner (truth.xml) with measurement noise (mariner/regenerate.sh). -->
<study version="1" title="Mariner: published derivatives against synthetic trials, fitted, with sensitivity and uncertainty"
       ship="mariner.xml" set="chislett1965-nonlinear">
  <description>Standard IMO manoeuvres of the Mariner class cargo ship predicted with the published PMM derivatives
    (Chislett and Strom-Tejsen 1965), validated against four SYNTHETIC trials (simulated from a perturbed Mariner with measurement noise), eight derivatives (six linear, two non-linear) fitted to a turning circle
    and a 20/20 zigzag (the other two trials held out), the sensitivity of the turning circle and the zigzag to the
    derivatives, and the Monte-Carlo uncertainty of the predictions before and after the fit.</description>

  <manoeuvre spec="turn:35"/>
  <manoeuvre spec="turn:-35"/>
  <manoeuvre spec="zigzag:10/10"/>
  <manoeuvre spec="zigzag:20/20"/>

  <trial file="turn35.csv" manoeuvre="turn:35" data_uncertainty_percent="1"/>
  <trial file="zigzag20.csv" manoeuvre="zigzag:20/20" data_uncertainty_percent="2"/>

  <fit free="Yv,Yr,Nv,Nr,Yd,Nd,Yvvv,Nvvr" trials="turn35,zigzag20"/>

  <sensitivity manoeuvre="turn:35" coefficients="Yv,Yr,Nv,Nr,Yd,Nd,Yvvv,Nvvr"
               metrics="advance_m,tactical_diameter_m,t90_s,steady_turning_diameter_m"/>
  <sensitivity manoeuvre="zigzag:20/20" coefficients="Yv,Yr,Nv,Nr,Yd,Nd,Yvvv,Nvvr"
               metrics="overshoots_deg_1,overshoots_deg_2,initial_turning_time_s"/>

  <uncertainty manoeuvre="turn:35" sigma="0.05" coefficients="Yv,Yr,Nv,Nr,Yd,Nd" samples="300" seed="1"/>
  <uncertainty manoeuvre="zigzag:20/20" from="fit" samples="200" seed="2"/>

  <reference ship="truth.xml" label="truth"/>
</study>
