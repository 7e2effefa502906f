id: syn-0900
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1804872186761082, volume: 0.10092592592592593, height: 0.6835387323943661}
- {id: 1, label: HEAD_UPARM, length: 0.08382570011930783, volume: 0.1457912457912458,
  height: 0.9084507042253522}
- {id: 2, label: BODY_LEGS, length: 0.11582461500337779, volume: 0.2792929292929293,
  height: 0.6614776377563627}
- {id: 3, label: UNLABELED, length: 0.016422918328236273, volume: 0.005892255892255892,
  height: 0.8028169014084506}
- {id: 4, label: ARM_A, length: 0.13458516791986405, volume: 0.09318181818181819,
  height: 0.79449423815621}
- {id: 5, label: LEG_B, length: 0.2292322060283002, volume: 0.19545454545454546, height: 0.24800469483568077}
- {id: 6, label: LEG_A, length: 0.23962217392480575, volume: 0.17946127946127946,
  height: 0.2361949474625531}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
