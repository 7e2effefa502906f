id: syn-2608
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 2
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_ARM, length: 0.08646040509218286, volume: 0.2074671192193466,
  height: 0.6867469879518072}
- {id: 1, label: HEAD_UPARM, length: 0.11053796257269702, volume: 0.1830717013152312,
  height: 0.891566265060241}
- {id: 2, label: LEG_B, length: 0.28552187710772864, volume: 0.2312261349172677, height: 0.3079819277108434}
- {id: 3, label: ARM_A, length: 0.2101779871476978, volume: 0.10956724649978784, height: 0.8426850258175561}
- {id: 4, label: LEG_A, length: 0.30730176807969367, volume: 0.26866779804836655,
  height: 0.2846943328871039}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
