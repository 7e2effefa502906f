id: syn-1848
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.20218964373982481, volume: 0.10556034070245955,
  height: 0.7360919540229887}
- {id: 1, label: LEG_B, length: 0.26069111981032794, volume: 0.24155421571442243,
  height: 0.2934472934472933}
- {id: 2, label: BODY_ARM, length: 0.11657904257821528, volume: 0.24519092736146997,
  height: 0.6725146198830411}
- {id: 3, label: HEAD_UPARM, length: 0.09933366900554587, volume: 0.17417934730596227,
  height: 0.8933333333333332}
- {id: 4, label: LEG_A, length: 0.32120652486608603, volume: 0.23351516891568566,
  height: 0.25711583924349873}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
