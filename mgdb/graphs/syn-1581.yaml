id: syn-1581
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10474635598066277, volume: 0.10343549184379634,
  height: 0.6290224650880389}
- {id: 1, label: LEG_A, length: 0.2497469942641999, volume: 0.25568462679189324, height: 0.23446435379336636}
- {id: 2, label: LOWBODY, length: 0.0709393007578657, volume: 0.15348492338111716,
  height: 0.5663544106167057}
- {id: 3, label: BODY, length: 0.02192258878685117, volume: 0.021873455264458722,
  height: 0.7117486338797814}
- {id: 4, label: LEG_A, length: 0.10791796321577538, volume: 0.16720217498764212,
  height: 0.3879781420765027}
- {id: 5, label: HEAD, length: 0.08926864336927587, volume: 0.13494809688581313, height: 0.8688524590163935}
- {id: 6, label: ARM_A, length: 0.2106112296130051, volume: 0.10170538803756797, height: 0.5668958223162347}
- {id: 7, label: LEG_B, length: 0.14484692401236407, volume: 0.06166584280771132,
  height: 0.13240857503152587}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
