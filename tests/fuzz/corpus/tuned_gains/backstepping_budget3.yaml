# aerobat tuned gains (docs/tuning.md); apply with --gains on simulate, compare or montecarlo
tuned_gains: 2
controller: backstepping
gains:
  position_frequency_radps: 3
  position_damping: 0.90000000000000002
  k_psi: 2
  c_psi: 6
  k_eta: 10
  k_T: 1
  c_T: 8
  k_zeta: 8
cost_before: 8.4473811308174778
cost_after: 8.331527174179099
evaluations: 3
stop_reason: "evaluation budget used"
seed: 1
inputs: "c52451c6b698ee2c"
training:
  - file: "train.yaml"
    fingerprint: "cba1d18ca2a67495"
command: "aerobat tune train.yaml --controller backstepping -o bs.yaml --budget 3 --seed 1 --journal bs.yaml.journal"
