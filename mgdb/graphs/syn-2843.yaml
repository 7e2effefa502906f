id: syn-2843
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LOWARM_A, length: 0.12479981009583822, volume: 0.05080160320641282,
  height: 0.5455737704918032}
- {id: 1, label: ARM_B, length: 0.04305312770384538, volume: 0.05390781563126252,
  height: 0.6393442622950819}
- {id: 2, label: LOWBODY, length: 0.03882016458809115, volume: 0.017134268537074147,
  height: 0.5620608899297425}
- {id: 3, label: LOWBODY, length: 0.03144389114292353, volume: 0.02044088176352705,
  height: 0.6659836065573771}
- {id: 4, label: LOWBODY, length: 0.03062464494498453, volume: 0.04519038076152304,
  height: 0.6229508196721312}
- {id: 5, label: BODY, length: 0.018692537956342504, volume: 0.019338677354709417,
  height: 0.7049180327868853}
- {id: 6, label: HEAD_UPARM, length: 0.07732487029538668, volume: 0.1508016032064128,
  height: 0.8688524590163935}
- {id: 7, label: LEG_B, length: 0.21694167220816357, volume: 0.2669338677354709, height: 0.2654342518311823}
- {id: 8, label: LOWBODY, length: 0.019946420565982108, volume: 0.027054108216432865,
  height: 0.5491803278688525}
- {id: 9, label: ARM_A, length: 0.17591199367096014, volume: 0.0940881763527054, height: 0.8168032786885245}
- {id: 10, label: LEG_A, length: 0.2224408668274822, volume: 0.2543086172344689, height: 0.25873129009265855}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 8]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 8]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 9]
- [6, 9]
- [7, 8]
- [7, 10]
- [8, 10]
