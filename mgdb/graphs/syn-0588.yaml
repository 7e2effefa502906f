id: syn-0588
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: BODY_ARM, length: 0.10263662584975954, volume: 0.22832077381621868,
  height: 0.6328125}
- {id: 1, label: HEAD_UPARM, length: 0.11612237002477434, volume: 0.17883252727477225,
  height: 0.8749999999999999}
- {id: 2, label: LEG_B, length: 0.2814263382780177, volume: 0.2450792936677539, height: 0.2574013157894736}
- {id: 3, label: ARM_A, length: 0.20824073479899724, volume: 0.10977392869193567,
  height: 0.8262310606060607}
- {id: 4, label: LEG_A, length: 0.29157393104845114, volume: 0.23799347654931954,
  height: 0.26339285714285704}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
