id: syn-2452
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l+reach_side_l+a_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
  left_arm_pose: reach_side_l
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16432934670016328, volume: 0.11614968371313161,
  height: 0.566304347826087}
- {id: 1, label: HEAD, length: 0.09230176977925782, volume: 0.13200213398369026, height: 0.7222222222222221}
- {id: 2, label: BODY, length: 0.06567944532036508, volume: 0.16713665116988036, height: 0.5383022774327121}
- {id: 3, label: LEG_B, length: 0.2299162915910877, volume: 0.22528770672966997, height: 0.22834512976070093}
- {id: 4, label: ARM_A, length: 0.17994183942005662, volume: 0.10944287782943372,
  height: 0.8040184453227932}
- {id: 5, label: LEG_A, length: 0.23660152916532726, volume: 0.2482280314000457, height: 0.2207061362935553}
- {id: 6, label: UNLABELED, length: 0.031229778023742227, volume: 0.0017529151741483117,
  height: 0.9891304347826086}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 6]
