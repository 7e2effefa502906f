id: syn-2848
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+lunge_l+kick_r+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: lunge_l
  left_arm_pose: kick_r
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.17267873291523245, volume: 0.08361665958351042,
  height: 0.654054054054054}
- {id: 1, label: BODY, length: 0.08115124741827703, volume: 0.2105822354441139, height: 0.6421421421421419}
- {id: 2, label: UNLABELED, length: 0.015094831927231017, volume: 0.009881002974925626,
  height: 0.7807807807807807}
- {id: 3, label: HEAD, length: 0.07164490785883026, volume: 0.1066723331916702, height: 0.8986486486486486}
- {id: 4, label: LEG_B, length: 0.24470648097539607, volume: 0.23778155546111346,
  height: 0.2591591591591591}
- {id: 5, label: LEG_A, length: 0.22734195485592773, volume: 0.24479388015299616,
  height: 0.282921219091432}
- {id: 6, label: ARM_A, length: 0.1873818440491053, volume: 0.1066723331916702, height: 0.7884134134134132}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 6]
- [4, 5]
