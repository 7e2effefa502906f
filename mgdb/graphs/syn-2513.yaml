id: syn-2513
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c4
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l+hands_on_head+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
  left_arm_pose: hands_on_head
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_B, length: 0.09569713040773904, volume: 0.0777147971360382,
  height: 0.5927318295739348}
- {id: 1, label: BODY, length: 0.06531261596266838, volume: 0.041766109785202864,
  height: 0.6928571428571427}
- {id: 2, label: ARM_B, length: 0.06850444687548043, volume: 0.06376789976133652,
  height: 0.761904761904762}
- {id: 3, label: UNLABELED, length: 0.013316809378144808, volume: 0.00589200477326969,
  height: 0.7142857142857143}
- {id: 4, label: LEG_B, length: 0.18703109957055714, volume: 0.21621420047732698,
  height: 0.2707850707850707}
- {id: 5, label: LOWARM_A, length: 0.08460820213995551, volume: 0.05765214797136039,
  height: 0.9661654135338344}
- {id: 6, label: LOWBODY, length: 0.054503892986532645, volume: 0.11030727923627685,
  height: 0.6063492063492063}
- {id: 7, label: HEAD, length: 0.08012813952458146, volume: 0.081145584725537, height: 0.8349206349206348}
- {id: 8, label: HEAD, length: 0.06966396784977065, volume: 0.020062649164677804,
  height: 0.9219047619047618}
- {id: 9, label: ARM_A, length: 0.08567539364946278, volume: 0.09337708830548927,
  height: 0.8089285714285713}
- {id: 10, label: LEG_A, length: 0.19555830165510724, volume: 0.2321002386634845,
  height: 0.2530778164924506}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [0, 10]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 6]
- [3, 7]
- [3, 9]
- [4, 6]
- [4, 10]
- [5, 7]
- [5, 8]
- [5, 9]
- [6, 7]
- [6, 9]
- [6, 10]
- [7, 8]
- [7, 9]
- [8, 9]
