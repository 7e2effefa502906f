id: syn-2716
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.11342095411388783, volume: 0.09621599082664441,
  height: 0.7336860670194002}
- {id: 1, label: LEG_B, length: 0.2753769595186018, volume: 0.24236422391327006, height: 0.29638028050726467}
- {id: 2, label: LOWBODY, length: 0.046871437995097805, volume: 0.03658917961013239,
  height: 0.6259259259259259}
- {id: 3, label: LOWBODY, length: 0.015257586250692385, volume: 0.012613363911185237,
  height: 0.6145404663923183}
- {id: 4, label: BODY, length: 0.06707850055223423, volume: 0.08672990722401751, height: 0.7046533713200379}
- {id: 5, label: HEAD_UPARM, length: 0.08716290005377174, volume: 0.16949859272386114,
  height: 0.9005083514887436}
- {id: 6, label: LEG_A, length: 0.28141070740182633, volume: 0.2533097049932242, height: 0.2816555872111427}
- {id: 7, label: ARM_A, length: 0.1134209541138878, volume: 0.10267903679766496, height: 0.7336860670194002}
edges:
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
