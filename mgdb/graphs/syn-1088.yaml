id: syn-1088
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_r+rest+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_r
  left_arm_pose: rest
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.170843745981559, volume: 0.10911165730337079, height: 0.8688683827100536}
- {id: 1, label: LEG_B, length: 0.23471751680878858, volume: 0.23771067415730338,
  height: 0.2622401073105297}
- {id: 2, label: BODY, length: 0.07612616074596301, volume: 0.19531250000000003, height: 0.6549295774647887}
- {id: 3, label: UNLABELED, length: 0.018594693636714035, volume: 0.00956811797752809,
  height: 0.7746478873239436}
- {id: 4, label: HEAD, length: 0.08169901399791867, volume: 0.13123244382022473, height: 0.8943661971830986}
- {id: 5, label: LEG_A, length: 0.2303278154098906, volume: 0.21822331460674158, height: 0.2746478873239437}
- {id: 6, label: ARM_A, length: 0.1594710380803956, volume: 0.09831460674157304, height: 0.740281690140845}
- {id: 7, label: UNLABELED, length: 0.028220015338770502, volume: 0.000526685393258427,
  height: 0.5943661971830987}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
