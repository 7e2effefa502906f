id: syn-3374
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 2
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.026006077634852152, volume: 0.001452960406828914,
  height: 0.5188755020080321}
- {id: 1, label: UNLABELED, length: 0.02115106328831872, volume: 0.00042378011865843324,
  height: 0.5251004016064257}
- {id: 2, label: ARM_A, length: 0.18031062975637555, volume: 0.09631916696936675,
  height: 0.7148594377510041}
- {id: 3, label: LEG_B, length: 0.28886488180943776, volume: 0.23992008717762442,
  height: 0.2669501535553981}
- {id: 4, label: BODY_ARM, length: 0.10309422425270556, volume: 0.24936432982201234,
  height: 0.6691209281570728}
- {id: 5, label: LEG_A, length: 0.27979272497409413, volume: 0.23513742583847927,
  height: 0.28313253012048195}
- {id: 6, label: HEAD_UPARM, length: 0.10078039828421619, volume: 0.17738224966702992,
  height: 0.8913548932572396}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
