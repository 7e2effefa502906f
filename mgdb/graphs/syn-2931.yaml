id: syn-2931
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l+head_on_shoulder_l+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_A, length: 0.1701276690998024, volume: 0.10336187095427021, height: 0.8775936706971188}
- {id: 1, label: LEG_B, length: 0.26642107909148394, volume: 0.23658383796199622,
  height: 0.2549407114624505}
- {id: 2, label: BODY, length: 0.08494043612171687, volume: 0.1926289413238672, height: 0.623885918003565}
- {id: 3, label: HEAD_UPARM, length: 0.23358244184754023, volume: 0.22280225516809357,
  height: 0.8789940218511646}
- {id: 4, label: LEG_A, length: 0.24492837383945656, volume: 0.2446230945917728, height: 0.2724509533020172}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
