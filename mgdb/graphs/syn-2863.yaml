id: syn-2863
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l+reach_side_l+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
  left_arm_pose: reach_side_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.20150671659472802, volume: 0.13060700139171394,
  height: 0.519304450338933}
- {id: 1, label: LEG_B, length: 0.18696006909813173, volume: 0.11776041109088962,
  height: 0.17011494252873563}
- {id: 2, label: LEG_A, length: 0.05211519829152138, volume: 0.08864147307568783,
  height: 0.3850574712643678}
- {id: 3, label: HEAD, length: 0.0730812815202475, volume: 0.10866074296113908, height: 0.7583652618135376}
- {id: 4, label: LOWBODY, length: 0.08284520994402514, volume: 0.18274274702922597,
  height: 0.528735632183908}
- {id: 5, label: BODY, length: 0.021677092572250894, volume: 0.03200942083288727,
  height: 0.6452107279693485}
- {id: 6, label: ARM_A, length: 0.15214967822571066, volume: 0.08039824429932556,
  height: 0.8389483419209933}
- {id: 7, label: LEG_A, length: 0.22966475375338466, volume: 0.2591799593191307, height: 0.24449233716475097}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 4]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
