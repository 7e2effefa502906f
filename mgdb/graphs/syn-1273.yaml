id: syn-1273
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.169225746408779, volume: 0.11021623041232602, height: 0.8893360160965798}
- {id: 1, label: LEG_B, length: 0.23375416484514777, volume: 0.22953689923837875,
  height: 0.2746478873239437}
- {id: 2, label: BODY, length: 0.06955570256902538, volume: 0.14785958154600368, height: 0.6700201207243464}
- {id: 3, label: UNLABELED, length: 0.010988051647920305, volume: 0.007791298257900727,
  height: 0.5633802816901409}
- {id: 4, label: HEAD, length: 0.08388031377641975, volume: 0.12807493653155916, height: 0.8934859154929576}
- {id: 5, label: LEG_A, length: 0.23820916730584887, volume: 0.20327409612185943,
  height: 0.26190476190476186}
- {id: 6, label: ARM_A, length: 0.19438685344685885, volume: 0.17324695789197234,
  height: 0.7221510883482715}
edges:
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 6]
