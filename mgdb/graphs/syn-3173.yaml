id: syn-3173
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_l+walk_r+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_l
  left_arm_pose: walk_r
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1782496557306868, volume: 0.10131402120352398, height: 0.7426697530864198}
- {id: 1, label: LEG_B, length: 0.2520715508076787, volume: 0.2526504404957444, height: 0.27786351165980794}
- {id: 2, label: BODY, length: 0.09254624637249736, volume: 0.19822308496341648, height: 0.6723822588020119}
- {id: 3, label: UNLABELED, length: 0.011434727415577889, volume: 0.0036583544870837695,
  height: 0.7901234567901235}
- {id: 4, label: HEAD, length: 0.0776915739603153, volume: 0.1196804539345976, height: 0.9012345679012346}
- {id: 5, label: ARM_A, length: 0.13281474970936413, volume: 0.10071673883828582,
  height: 0.7180246913580247}
- {id: 6, label: LEG_A, length: 0.2551914960038798, volume: 0.2237569060773481, height: 0.2616108171663727}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 6]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
