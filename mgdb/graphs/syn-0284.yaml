id: syn-0284
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: LEG_A, length: 0.233798692592572, volume: 0.25724962630792225, height: 0.22096908939014195}
- {id: 1, label: ARM_B, length: 0.19291818197913377, volume: 0.10493273542600896,
  height: 0.7924836601307189}
- {id: 2, label: BODY, length: 0.07737313297869766, volume: 0.195067264573991, height: 0.5412698412698412}
- {id: 3, label: LEG_A, length: 0.09621880226904429, volume: 0.1708520179372197, height: 0.3580246913580247}
- {id: 4, label: HEAD, length: 0.07743817599584665, volume: 0.10582959641255604, height: 0.7998866213151928}
- {id: 5, label: ARM_A, length: 0.19288055657089398, volume: 0.09745889387144992,
  height: 0.5237182995803686}
- {id: 6, label: LEG_B, length: 0.1293724576138116, volume: 0.06860986547085202, height: 0.13135495744191394}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
