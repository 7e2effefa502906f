id: syn-1905
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_r+a_pose+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_r
  left_arm_pose: a_pose
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19126071636918807, volume: 0.0978719325153374, height: 0.8752941176470587}
- {id: 1, label: LEG_B, length: 0.26306571348460844, volume: 0.24405674846625763,
  height: 0.25711583924349873}
- {id: 2, label: BODY, length: 0.08036731604824611, volume: 0.19929064417177914, height: 0.6669281045751635}
- {id: 3, label: HEAD, length: 0.07972034206914956, volume: 0.11857745398773004, height: 0.8991666666666666}
- {id: 4, label: ARM_A, length: 0.17164687841333756, volume: 0.10429447852760734,
  height: 0.7360919540229887}
- {id: 5, label: LEG_A, length: 0.21393903361547023, volume: 0.2359087423312883, height: 0.2934472934472933}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
