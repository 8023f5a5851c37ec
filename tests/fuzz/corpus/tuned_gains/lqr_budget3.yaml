# aerobat tuned gains (docs/tuning.md); apply with --gains on simulate, compare or montecarlo
tuned_gains: 2
controller: lqr
gains:
  position_m: 0.5
  velocity_mps: 2
  attitude_deg: 20.05352282957881
  rate_radps: 2
  thrust_N: 1
  thrust_rate_Nps: 10
  thrust_ddot_Nps2: 100
  moment_Nm: 0.10000000000000001
cost_before: 8.4843447977570854
cost_after: 8.4769454252335805
evaluations: 3
stop_reason: "evaluation budget used"
seed: 1
inputs: "2893258072f1ec1a"
training:
  - file: "train.yaml"
    fingerprint: "cba1d18ca2a67495"
command: "aerobat tune train.yaml --controller lqr -o lqr.yaml --budget 3 --seed 1 --journal lqr.yaml.journal"
