id: syn-3280
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r+hands_on_hips+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_hips
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.18689187425601647, volume: 0.09662576687116566,
  height: 0.8490805326569435}
- {id: 1, label: BODY, length: 0.07034524643712772, volume: 0.15314417177914114, height: 0.6862745098039216}
- {id: 2, label: LEG_B, length: 0.2114912694092557, volume: 0.23803680981595093, height: 0.46839532041208315}
- {id: 3, label: UNLABELED, length: 0.012037533814987109, volume: 0.0038343558282208593,
  height: 0.7951807228915664}
- {id: 4, label: HEAD, length: 0.0738937965195915, volume: 0.12001533742331288, height: 0.9036144578313253}
- {id: 5, label: ARM_A, length: 0.20318009345650617, volume: 0.1651073619631902, height: 0.7328260410061298}
- {id: 6, label: LEG_A, length: 0.24216018610651532, volume: 0.22323619631901842,
  height: 0.26786390846404484}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
