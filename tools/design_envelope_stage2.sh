#!/bin/sh
# Stage 2 of the envelope design (docs/controllers.md): from stage 1's best point
# (tools/design_envelope.sh), both controllers' shallow and 5 m steps with tighter
# hinges (ISE ratio 1.02, IAE ratio 1.055), the +-30 % corners as limits. It ran with
# K_int = 3 (the preset then; the shipped 15 was chosen afterwards, docs/controllers.md),
# hence the --set below: with it the run is reproducible on the shipped code.
STEP="NOMINAL*(ISE/ISE0 + 3*IAE/IAE0 + 30*max(0, IAE/IAE0 - 1.055) + 30*max(0, ISE/ISE0 - 1.02) + 10*max(0, overshoot - 2.5) + 10*max(0, TV - 1.8))"
CORNER="$STEP + 20*max(0, overshoot - 8)"
E=diagrams/envelope
exec divesim optimize $E/anfsmc_dive_0p5m.yaml $E/anfsmc_dive_1m.yaml diagrams/anfsmc_dive_2m.yaml \
  diagrams/anfsmc_dive_5m.yaml $E/fsmc_dive_0p5m.yaml diagrams/fsmc_dive_2m.yaml diagrams/fsmc_dive_5m.yaml \
  --set simulation.dt=0.01 --set simulation.log_every=1 --set simulation.backend=c \
  --set ctrl.e_max=inf --set ctrl.Kp=60.2948406 --set ctrl.Ki=47.1403629 --set ctrl.Kd=11.94575592 \
  --set ctrl.e_knee=0.1067952763 --set ctrl.k1=0.84942507 --set ctrl.p=1.67848786 --set ctrl.K_int=3 \
  --param ctrl.Kp=20:150:log --param ctrl.Ki=15:150:log --param ctrl.Kd=4:40:log \
  --param ctrl.e_knee=0.03:1:log --param ctrl.k1=0.2:3:log --param ctrl.p=0.5:10:log \
  --corners plant.k_B=0.7,1.3 --corners plant.k_Mq=0.7,1.3 --corners plant.k_Mds=0.7,1.3 \
  --corners plant.k_Iy=0.7,1.3 --corners plant.k_Mqdot=0.7,1.3 --over worst --nominal --aggregate sum \
  --define ISE0=0.2590,1.3496,7.158,69.08,0.2590,7.158,69.08 \
  --define IAE0=0.6582,1.7092,4.520,17.85,0.6582,4.520,17.85 \
  --cost "$STEP" --cost "$STEP" --cost "$CORNER" --cost "$CORNER" --cost "$STEP" --cost "$CORNER" \
  --cost "$CORNER" \
  --seed 2 --popsize 5 --maxiter 8 --polish-iter 2 --scheduler none --no-progress \
  --out results/envelope_design2 "$@"
