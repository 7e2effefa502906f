id: syn-1154
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_r+walk_r+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_r
  left_arm_pose: walk_r
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17793104231999896, volume: 0.1073889906656198, height: 0.8688683827100536}
- {id: 1, label: LEG_B, length: 0.24445455803256397, volume: 0.24086190351565906,
  height: 0.2622401073105297}
- {id: 2, label: BODY, length: 0.08315354344954287, volume: 0.17778940940416993, height: 0.6549295774647887}
- {id: 3, label: UNLABELED, length: 0.014695348415199792, volume: 0.007066213033237372,
  height: 0.7746478873239436}
- {id: 4, label: HEAD, length: 0.0836036911146358, volume: 0.14402861380092472, height: 0.8943661971830986}
- {id: 5, label: LEG_A, length: 0.24033290155644013, volume: 0.2180057576550641, height: 0.2746478873239437}
- {id: 6, label: ARM_A, length: 0.15582891511161856, volume: 0.10485911192532495,
  height: 0.6692957746478873}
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
