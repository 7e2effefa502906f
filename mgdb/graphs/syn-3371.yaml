id: syn-3371
topology: ARM*2+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.10352931327444531, volume: 0.07668861253352842,
  height: 0.8079268292682927}
- {id: 1, label: HEAD_UPARM, length: 0.09187041434960985, volume: 0.18556449646427703,
  height: 0.9024390243902439}
- {id: 2, label: LEG_B, length: 0.2927697134670468, volume: 0.2303706413069983, height: 0.2699665231946437}
- {id: 3, label: BODY_ARM, length: 0.07578691349472592, volume: 0.11990977810290174,
  height: 0.6469668542839274}
- {id: 4, label: ARM_A, length: 0.040517188796299994, volume: 0.06394781760546209,
  height: 0.7677119628339141}
- {id: 5, label: LEG_A, length: 0.3130486046531259, volume: 0.2606071689831749, height: 0.3066202090592335}
- {id: 6, label: LOWARM_A, length: 0.08247785196474627, volume: 0.06291148500365765,
  height: 0.7235772357723578}
edges:
- [0, 1]
- [0, 4]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
