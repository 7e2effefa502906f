id: syn-1862
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.10729521422759418, volume: 0.09567176790911651,
  height: 0.7219251336898395}
- {id: 1, label: BODY, length: 0.0646275710612717, volume: 0.07398366350577411, height: 0.6635182998819362}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.11569377595956286, volume: 0.22608205802272086,
  height: 0.8759740259740258}
- {id: 3, label: LEG_B, length: 0.3304106738419675, volume: 0.28701530372734957, height: 0.2707292707292707}
- {id: 4, label: LEG_A, length: 0.27280298246187223, volume: 0.23190310768941882,
  height: 0.45273331319842947}
- {id: 5, label: ARM_A, length: 0.10916978244773148, volume: 0.08534409914562013,
  height: 0.7186147186147186}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
