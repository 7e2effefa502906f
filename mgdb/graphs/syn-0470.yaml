id: syn-0470
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2390535844927904, volume: 0.19863945578231296, height: 0.26071945650963363}
- {id: 1, label: ARM_B, length: 0.12060966312129545, volume: 0.10570381998953429,
  height: 0.6605783866057837}
- {id: 2, label: BODY, length: 0.09282440204306366, volume: 0.20805860805860807, height: 0.6569970453934999}
- {id: 3, label: UNLABELED, length: 0.015299730829450008, volume: 0.00858189429618001,
  height: 0.7808219178082191}
- {id: 4, label: HEAD_UPARM, length: 0.09772160228442223, volume: 0.18723181580324438,
  height: 0.8972602739726028}
- {id: 5, label: LEG_A, length: 0.24128812469805316, volume: 0.19665096807953952,
  height: 0.25581648184387906}
- {id: 6, label: ARM_A, length: 0.19320289253092512, volume: 0.09513343799058085,
  height: 0.8123287671232875}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
