id: syn-2261
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.21405657008696374, volume: 0.11196247068021892,
  height: 0.740495137046861}
- {id: 1, label: LEG_B, length: 0.30443071759194495, volume: 0.2591868647380766, height: 0.2764423076923077}
- {id: 2, label: BODY_ARM, length: 0.09341867914664133, volume: 0.190539483971853,
  height: 0.6730769230769231}
- {id: 3, label: HEAD_UPARM, length: 0.1183751627954357, volume: 0.1933541829554339,
  height: 0.8846153846153845}
- {id: 4, label: LEG_A, length: 0.2697188703790144, volume: 0.2449569976544175, height: 0.4682692307692307}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
