id: syn-0667
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_l+arms_raised+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_l
  left_arm_pose: arms_raised
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.15822239268185434, volume: 0.09094992140130248,
  height: 0.6948412698412697}
- {id: 1, label: BODY, length: 0.014949780806430014, volume: 0.01740399730518751,
  height: 0.6772486772486773}
- {id: 2, label: HEAD, length: 0.07612598678018015, volume: 0.11318212441050976, height: 0.7738095238095238}
- {id: 3, label: LEG_B, length: 0.24196606103038054, volume: 0.22333258477430942,
  height: 0.2380952380952381}
- {id: 4, label: LOWBODY, length: 0.08130702728092677, volume: 0.21154278014821465,
  height: 0.5659722222222222}
- {id: 5, label: LEG_A, length: 0.24926507469001863, volume: 0.2381540534471143, height: 0.22883597883597873}
- {id: 6, label: ARM_A, length: 0.17816367673020958, volume: 0.10543453851336176,
  height: 0.8331964969896004}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
