id: syn-0756
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.1993308804798206, volume: 0.10087012568482116, height: 0.6398180751173709}
- {id: 1, label: LOWBODY, length: 0.06973009003082607, volume: 0.15823396712858528,
  height: 0.46551101480678947}
- {id: 2, label: LEG_B, length: 0.20988416854076986, volume: 0.2346116661295521, height: 0.19879275653923548}
- {id: 3, label: BODY, length: 0.024552545641551553, volume: 0.02921903534214202,
  height: 0.5856807511737089}
- {id: 4, label: HEAD, length: 0.08479102377137573, volume: 0.11139757224191645, height: 0.7109322602280347}
- {id: 5, label: LEG_A, length: 0.22816130896364475, volume: 0.2887528198517564, height: 0.21524015890213077}
- {id: 6, label: ARM_A, length: 0.1835499825720115, volume: 0.07691481362122679, height: 0.8157681722519022}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
