id: syn-2325
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+knee_raised_l+a_pose+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: knee_raised_l
  left_arm_pose: a_pose
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.17396378174421873, volume: 0.11219210871747357,
  height: 0.8371794871794873}
- {id: 1, label: LEG_B, length: 0.25614222698892053, volume: 0.25611921859315884,
  height: 0.2764423076923077}
- {id: 2, label: BODY, length: 0.07395713667625654, volume: 0.15334723187398658, height: 0.6666666666666669}
- {id: 3, label: UNLABELED, length: 0.014114936757528186, volume: 0.0068720562118755315,
  height: 0.7692307692307692}
- {id: 4, label: HEAD, length: 0.09299069455388306, volume: 0.1359740560574473, height: 0.8910256410256411}
- {id: 5, label: LEG_A, length: 0.22111694307786273, volume: 0.23851440043239908,
  height: 0.4679487179487179}
- {id: 6, label: ARM_A, length: 0.16771428020133033, volume: 0.09698092811365919,
  height: 0.7394688644688645}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
