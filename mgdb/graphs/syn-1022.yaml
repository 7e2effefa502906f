id: syn-1022
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: BODY_ARM, length: 0.10038323519196356, volume: 0.2399252735521751,
  height: 0.6644900497512437}
- {id: 1, label: LEG_B, length: 0.3058157223625631, volume: 0.2551374432879637, height: 0.27398720682302774}
- {id: 2, label: HEAD_UPARM, length: 0.083885428576532, volume: 0.15559113957832935,
  height: 0.8948590381426202}
- {id: 3, label: LEG_A, length: 0.2857009961235631, volume: 0.23974735343830622, height: 0.2878464818763325}
- {id: 4, label: ARM_A, length: 0.2242146177453782, volume: 0.1095987901432257, height: 0.8355366027007817}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
