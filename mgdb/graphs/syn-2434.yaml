id: syn-2434
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.11426003747978022, volume: 0.10747735298633501,
  height: 0.8515607199817727}
- {id: 1, label: UNLABELED, length: 0.0440288421716179, volume: 0.007216336557653923,
  height: 0.9648268398268398}
- {id: 2, label: LOWARM_A, length: 0.039250519505023534, volume: 0.012590204206970674,
  height: 0.9859307359307359}
- {id: 3, label: HEAD, length: 0.10067001113303338, volume: 0.13135267925687086, height: 0.884090909090909}
- {id: 4, label: LEG_B, length: 0.2154891765601255, volume: 0.23721787194841085, height: 0.40205627705627706}
- {id: 5, label: BODY, length: 0.06386564587991432, volume: 0.14509442653155227, height: 0.6567460317460317}
- {id: 6, label: LEG_A, length: 0.21785299037784905, volume: 0.25564256103178257,
  height: 0.2795815295815296}
- {id: 7, label: ARM_A, length: 0.15079470605815165, volume: 0.09949332105020728,
  height: 0.8282579489476044}
- {id: 8, label: UNLABELED, length: 0.022984061139658177, volume: 0.001458621219100261,
  height: 0.8311688311688311}
- {id: 9, label: UNLABELED, length: 0.03080400969484629, volume: 0.002456625211116229,
  height: 0.823747680890538}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
