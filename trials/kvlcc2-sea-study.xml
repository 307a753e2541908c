<?xml version="1.0" encoding="UTF-8"?>
<!-- Sea-trial records and the question before a fitted model is handed over: does it predict what it
     has not seen? Five imported runs of the SYNTHETIC sea-trial set trials/kvlcc2-sea (10 Hz, gusting
     measured wind, GNSS freezes), the tutorial's start (a sister ship's linear hull derivatives, wind
     coefficients filled from the windage areas: kvlcc2-sea/start-wind.xml, made by
     kvlcc2-sea/regenerate.sh), and the cross-validation of a fit of the hull and the wind (leave one
     trial out, held-out windows of 10, 30 and 60 s). The README's tutorial runs the same commands.
     Run it with shipfit report, giving the option study the value trials/kvlcc2-sea-study.xml and the
     option out the value sea-report.html (docs/report.md). -->
<study version="1" title="KVLCC2 sea trials: cross-validation of a hull and wind fit"
       ship="kvlcc2-sea/start-wind.xml">
  <description>Five free-running runs with the measured wind and revolutions as inputs, predicted from their
    measured initial states by the start model; the cross-validation fits Yv, Yr, Nv, Nr and the three wind
    coefficients to four runs at a time, with a prior on each run's measured initial state, and predicts the
    fifth in windows from their measured first states.</description>

  <trial file="kvlcc2-sea/imported/turn+35-raw.csv" manoeuvre="turn:35"/>
  <trial file="kvlcc2-sea/imported/zigzag+20-raw.csv" manoeuvre="zigzag:20/20"/>
  <trial file="kvlcc2-sea/imported/turn-20-raw.csv" manoeuvre="turn:-20"/>
  <trial file="kvlcc2-sea/imported/turn-35-raw.csv" manoeuvre="turn:-35"/>
  <trial file="kvlcc2-sea/imported/zigzag-10-raw.csv" manoeuvre="zigzag:-10/10"/>

  <crossval free="Yv,Yr,Nv,Nr,wind_cx,wind_cy,wind_cn" folds="loto" horizon="10,30,60" initial_state="prior"
            sigma="x=0.05,y=0.05,psi=0.3,u=0.01,v=0.01,r=0.2"/>
</study>
