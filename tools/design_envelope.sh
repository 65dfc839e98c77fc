#!/bin/sh
# The tuned preset's design across the envelope (docs/controllers.md, "The tuned design").
# Steps 0.5, 1, 2, 5 and 20 m (ANFSMC) and 2 m (FSMC) judged at the nominal plant
# against their open-loop optima inside the envelope (tools/envelope_report.py), the
# 32 corners of the five plant factors at +-30 % as limits (2 m and 5 m overshoot), and
# the shaped staircase held to its TV line. (The slow sinusoid and the noisy dive are
# checked afterwards, not designed for: every scenario runs all 33 plants, and these
# would have doubled the CPU time.)
# The 20 m normalisers (2849, 200.5) are estimates used before its optimum was in (the
# controller start / 1.01); the 20 m step is a glide at the pitch limit and its ratio barely
# moves with the gains. Extra arguments are passed on (e.g. --maxiter 2 for a trial).
# It ran on commit d17729b, whose preset had K_int 3, k1 1.0512, p 1.376 (the start's k1
# and p) and whose staircase prefilter was wn 0.5, accel_max 0.17: the --set below restore
# the controller's; the staircase's prefilter has since changed (docs/reproduction.md), so on
# the shipped diagrams the staircase term, and with it the search, may differ.
STEP="NOMINAL*(ISE/ISE0 + 3*IAE/IAE0 + 30*max(0, IAE/IAE0 - 1.06) + 30*max(0, ISE/ISE0 - 1.025) + 10*max(0, overshoot - 2.5) + 10*max(0, TV - 1.8))"
CORNER="$STEP + 20*max(0, overshoot - 8)"
STAIR="NOMINAL*(ISE/ISE0 + 10*max(0, TV - 1.8) + 10*max(0, overshoot - 2.5))"
E=diagrams/envelope
exec divesim optimize $E/anfsmc_dive_0p5m.yaml $E/anfsmc_dive_1m.yaml diagrams/anfsmc_dive_2m.yaml \
  diagrams/anfsmc_dive_5m.yaml $E/anfsmc_dive_20m.yaml diagrams/fsmc_dive_2m.yaml \
  diagrams/anfsmc_staircase.yaml \
  --set simulation.dt=0.01 --set simulation.log_every=1 --set simulation.backend=c \
  --set ctrl.e_max=inf --set ctrl.Kp=52 --set ctrl.Ki=50 --set ctrl.Kd=14.263 --set ctrl.e_knee=0.4 \
  --set ctrl.k1=1.0512 --set ctrl.p=1.376 --set ctrl.K_int=3 \
  --param ctrl.Kp=5:150:log --param ctrl.Ki=10:150:log --param ctrl.Kd=4:50:log \
  --param ctrl.e_knee=0.02:5:log --param ctrl.k1=0.05:3:log --param ctrl.p=0.5:40:log \
  --corners plant.k_B=0.7,1.3 --corners plant.k_Mq=0.7,1.3 --corners plant.k_Mds=0.7,1.3 \
  --corners plant.k_Iy=0.7,1.3 --corners plant.k_Mqdot=0.7,1.3 --over worst --nominal --aggregate sum \
  --define ISE0=0.2590,1.3496,7.158,69.08,2849,7.158,0.173 \
  --define IAE0=0.6582,1.7092,4.520,17.85,200.5,4.520,1 \
  --cost "$STEP" --cost "$STEP" --cost "$CORNER" --cost "$CORNER" --cost "$STEP" --cost "$CORNER" \
  --cost "$STAIR" \
  --seed 1 --popsize 5 --maxiter 10 --polish-iter 2 --scheduler none --no-progress \
  --out results/envelope_design "$@"
