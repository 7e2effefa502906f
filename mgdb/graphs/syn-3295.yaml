id: syn-3295
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r+head_on_shoulder_l+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.0980242831619648, volume: 0.07467628016480282, height: 0.7357110196616369}
- {id: 1, label: LEG_B, length: 0.2409329744933333, volume: 0.22152736904061213, height: 0.4194519722975007}
- {id: 2, label: BODY, length: 0.07448629822260829, volume: 0.13471159505591523, height: 0.6672997784108896}
- {id: 3, label: HEAD_UPARM, length: 0.30092095649928197, volume: 0.32305768098881693,
  height: 0.9367963351191865}
- {id: 4, label: LEG_A, length: 0.2856354876228116, volume: 0.24602707474985283, height: 0.2800640146319158}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
