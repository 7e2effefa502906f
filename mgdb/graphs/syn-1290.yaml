id: syn-1290
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l+head_on_shoulder_l+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.21405901622709006, volume: 0.14842059714409347,
  height: 0.894824016563147}
- {id: 1, label: BODY, length: 0.07716582169045774, volume: 0.19238424924275208, height: 0.6304347826086957}
- {id: 2, label: LEG_B, length: 0.2536792301636681, volume: 0.24915620943314584, height: 0.2594556380346412}
- {id: 3, label: ARM_A, length: 0.05497758688290657, volume: 0.08576373864128084,
  height: 0.8115942028985507}
- {id: 4, label: LEG_A, length: 0.23658094681210554, volume: 0.21722198182604935,
  height: 0.2732414280664546}
- {id: 5, label: HEAD_UPARM, length: 0.163537398223772, volume: 0.1070532237126785,
  height: 0.9185407296351825}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
