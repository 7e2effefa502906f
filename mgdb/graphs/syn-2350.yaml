id: syn-2350
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l+arms_raised+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
  left_arm_pose: arms_raised
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.10399352121199457, volume: 0.07812265707002548,
  height: 0.5122373835824128}
- {id: 1, label: LOWBODY, length: 0.07097484412108696, volume: 0.0419103313840156,
  height: 0.5987654320987653}
- {id: 2, label: ARM_B, length: 0.07444338841622267, volume: 0.06792622582096265,
  height: 0.6584362139917695}
- {id: 3, label: UNLABELED, length: 0.011213112592724712, volume: 0.005922926975558554,
  height: 0.617283950617284}
- {id: 4, label: LEG_B, length: 0.20324562019385772, volume: 0.21734892787524365,
  height: 0.23401178956734506}
- {id: 5, label: BODY, length: 0.020934745126868756, volume: 0.026915579547158494,
  height: 0.625514403292181}
- {id: 6, label: LOWBODY, length: 0.06087118934939649, volume: 0.11433498275603539,
  height: 0.529281418170307}
- {id: 7, label: HEAD, length: 0.07507644212241385, volume: 0.12528115159694106, height: 0.746656378600823}
- {id: 8, label: LEG_A, length: 0.21251208165493107, volume: 0.23331833858149648,
  height: 0.21870922412927832}
- {id: 9, label: ARM_A, length: 0.1667350552105032, volume: 0.0889188783925626, height: 0.8377804327625117}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [0, 8]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 9]
- [6, 8]
- [7, 9]
