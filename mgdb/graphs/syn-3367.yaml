id: syn-3367
topology: ARM*2+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.0641393298889021, volume: 0.004044970554993754,
  height: 0.5396129974443227}
- {id: 1, label: ARM_B, length: 0.1543445093429656, volume: 0.1098685384569627, height: 0.7137837062535858}
- {id: 2, label: LEG_B, length: 0.26171518454895126, volume: 0.24745702218785318,
  height: 0.26661749036964183}
- {id: 3, label: BODY_ARM, length: 0.07897804429901926, volume: 0.15376836595086552,
  height: 0.6565010040160644}
- {id: 4, label: LEG_A, length: 0.2479410353978215, volume: 0.23329962524537506, height: 0.2610441767068273}
- {id: 5, label: HEAD_UPARM, length: 0.10206638479593563, volume: 0.16637915650466956,
  height: 0.8792312105565118}
- {id: 6, label: ARM_A, length: 0.09081551172640466, volume: 0.08518232109928024,
  height: 0.7225150602409638}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
