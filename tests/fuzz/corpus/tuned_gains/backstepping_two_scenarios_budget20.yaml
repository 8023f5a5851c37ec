# aerobat tuned gains (docs/tuning.md); apply with --gains on simulate, compare or montecarlo
tuned_gains: 2
controller: backstepping
gains:
  position_frequency_radps: 5.9822705378668299
  position_damping: 0.8840373721354704
  k_psi: 1.9272165113588997
  c_psi: 5.9449558705919028
  k_eta: 10.299434302960771
  k_T: 0.99896246150259349
  c_T: 7.7890840827327423
  k_zeta: 7.786910832653013
cost_before: 8.4473811308174778
cost_after: 8.0519236856178154
evaluations: 20
stop_reason: "evaluation budget used"
seed: 1
inputs: "a48c6d608c9aacc0"
training:
  - file: "train.yaml"
    fingerprint: "cba1d18ca2a67495"
  - file: "second.yaml"
    fingerprint: "106dd9a363873059"
command: "aerobat tune train.yaml second.yaml --controller backstepping -o bs_two.yaml --budget 20 --seed 1 --journal bs_two.yaml.journal"
