id: syn-1359
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.2003900412604324, volume: 0.09052003631176242, height: 0.73515625}
- {id: 1, label: LEG_B, length: 0.2515537350067782, volume: 0.242899753598755, height: 0.28954081632653056}
- {id: 2, label: BODY, length: 0.09737215872094179, volume: 0.22085332641680716, height: 0.6944444444444444}
- {id: 3, label: LEG_A, length: 0.26641922552593483, volume: 0.22902347296070547,
  height: 0.29375}
- {id: 4, label: HEAD_UPARM, length: 0.07918379426022663, volume: 0.13098171443392556,
  height: 0.9116666666666665}
- {id: 5, label: ARM_A, length: 0.1050810452256861, volume: 0.08572169627804435, height: 0.7677631578947369}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
