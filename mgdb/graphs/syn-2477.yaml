id: syn-2477
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.2110263081089182, volume: 0.12484921592279856, height: 0.841091492776886}
- {id: 1, label: LEG_B, length: 0.26354479626303723, volume: 0.24917068757539207,
  height: 0.2281456689776077}
- {id: 2, label: UNLABELED, length: 0.012928837502404263, volume: 0.009951749095295536,
  height: 0.6516853932584269}
- {id: 3, label: HEAD_UPARM, length: 0.09430750398911783, volume: 0.1703860072376357,
  height: 0.7584269662921348}
- {id: 4, label: BODY, length: 0.08058212653801018, volume: 0.15477985524728588, height: 0.5612983770287141}
- {id: 5, label: LEG_A, length: 0.2555631816547475, volume: 0.21871230398069963, height: 0.23604215660656727}
- {id: 6, label: ARM_A, length: 0.08204724594376461, volume: 0.07215018094089265,
  height: 0.6112359550561799}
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
