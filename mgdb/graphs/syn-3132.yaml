id: syn-3132
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+t_pose+rest+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: t_pose
  left_arm_pose: rest
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.02624936182193772, volume: 0.001201832795012394,
  height: 0.9618473895582331}
- {id: 1, label: ARM_B, length: 0.16682111933886654, volume: 0.0955457072034853, height: 0.8897407813070465}
- {id: 2, label: UNLABELED, length: 0.019011519927713185, volume: 0.0007511454968827463,
  height: 0.9734939759036144}
- {id: 3, label: LEG_B, length: 0.22746447423091404, volume: 0.2533613760985503, height: 0.2671819352883231}
- {id: 4, label: BODY, length: 0.08120297528232462, volume: 0.20280928415834149, height: 0.6749101669837244}
- {id: 5, label: HEAD, length: 0.07635631191553031, volume: 0.11282205363178849, height: 0.9082998661311914}
- {id: 6, label: ARM_A, length: 0.16007701017139156, volume: 0.09802448734319838,
  height: 0.7562248995983933}
- {id: 7, label: LEG_A, length: 0.21951730444698184, volume: 0.23368136408022233,
  height: 0.2556894243641231}
- {id: 8, label: UNLABELED, length: 0.023299922864340253, volume: 0.0018027491925185909,
  height: 0.6457831325301205}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 8]
