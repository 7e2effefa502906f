id: syn-2540
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l+head_on_shoulder_l+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_A, length: 0.2094801275598551, volume: 0.14815921141064897, height: 0.8886743886743889}
- {id: 1, label: LEG_B, length: 0.20680142657043096, volume: 0.23052796654469418,
  height: 0.2646825396825397}
- {id: 2, label: BODY, length: 0.07959426066649863, volume: 0.1815398401911732, height: 0.6}
- {id: 3, label: ARM_A, length: 0.06770391841503584, volume: 0.10230751997610335,
  height: 0.8007326007326008}
- {id: 4, label: LEG_A, length: 0.21958830786103778, volume: 0.22783959375700097,
  height: 0.25816326530612244}
- {id: 5, label: HEAD, length: 0.05088180810238717, volume: 0.020312149951459937,
  height: 0.9074074074074074}
- {id: 6, label: ARM_B, length: 0.16595015082475445, volume: 0.08931371816891943,
  height: 0.9154761904761906}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
