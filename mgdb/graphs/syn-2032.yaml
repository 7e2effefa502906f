id: syn-2032
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.19027112109685398, volume: 0.11425873465533522,
  height: 0.8414820473644005}
- {id: 1, label: LEG_B, length: 0.26692401787737563, volume: 0.2592067988668555, height: 0.26785714285714285}
- {id: 2, label: BODY, length: 0.01924381171664769, volume: 0.026628895184135973,
  height: 0.7467532467532467}
- {id: 3, label: HEAD_UPARM, length: 0.09955822910635087, volume: 0.17516525023607177,
  height: 0.8831168831168832}
- {id: 4, label: LOWBODY, length: 0.06902292626982302, volume: 0.12870632672332388,
  height: 0.6493506493506493}
- {id: 5, label: LEG_A, length: 0.2669240178773756, volume: 0.2299338999055713, height: 0.26785714285714285}
- {id: 6, label: ARM_A, length: 0.088055876055573, volume: 0.06610009442870632, height: 0.70995670995671}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
