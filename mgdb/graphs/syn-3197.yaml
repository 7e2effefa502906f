id: syn-3197
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l+knee_raised_r+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
  left_arm_pose: knee_raised_r
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.1600872091432103, volume: 0.10406110564924755, height: 0.6865736704446382}
- {id: 1, label: LEG_B, length: 0.2574155556827839, volume: 0.2572033577856765, height: 0.25955955955955956}
- {id: 2, label: HEAD, length: 0.08222085053211678, volume: 0.12402631777962642, height: 0.8910969793322733}
- {id: 3, label: BODY, length: 0.07973778912285341, volume: 0.18785449595401954, height: 0.6489136195018549}
- {id: 4, label: ARM_A, length: 0.1890151022145466, volume: 0.09400287378053393, height: 0.8074324324324323}
- {id: 5, label: LEG_A, length: 0.2315234933044889, volume: 0.2328518490508962, height: 0.2703681942812379}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
