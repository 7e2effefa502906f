id: syn-1198
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat+lunge_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
  left_arm_pose: lunge_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.09059311510125194, volume: 0.10343372985742005,
  height: 0.6307435254803675}
- {id: 1, label: LEG_B, length: 0.2602745143927708, volume: 0.2697207458027503, height: 0.247036510194405}
- {id: 2, label: BODY, length: 0.05683371993718388, volume: 0.0915380072555471, height: 0.579479000531632}
- {id: 3, label: ARM_A, length: 0.03967777776163506, volume: 0.05753817598920104,
  height: 0.7202729044834307}
- {id: 4, label: LEG_A, length: 0.259268154519186, volume: 0.2632245001265502, height: 0.24561403508771934}
- {id: 5, label: HEAD_UPARM, length: 0.09637936220665548, volume: 0.14890744959082086,
  height: 0.8771929824561402}
- {id: 6, label: ARM_A, length: 0.19697335608131675, volume: 0.06563739137771027,
  height: 0.8456140350877192}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
