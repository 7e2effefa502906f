id: syn-1997
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+lunge_l+kick_r+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: lunge_l
  left_arm_pose: kick_r
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.1637405072821942, volume: 0.09531882829424505, height: 0.6739130434782609}
- {id: 1, label: HEAD, length: 0.0831713483630741, volume: 0.11858340397475745, height: 0.8899456521739131}
- {id: 2, label: LEG_B, length: 0.25151698689306845, volume: 0.25346142978242436,
  height: 0.25615366919714744}
- {id: 3, label: BODY, length: 0.07691798909094437, volume: 0.19525289629838932, height: 0.6384863123993559}
- {id: 4, label: ARM_A, length: 0.18369927709521142, volume: 0.10972967881699161,
  height: 0.7828282828282829}
- {id: 5, label: LEG_A, length: 0.24095389127550743, volume: 0.22765376283319202,
  height: 0.2734069473199908}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
