id: syn-2206
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1485948846060807, volume: 0.10135377121982667, height: 0.808641975308642}
- {id: 1, label: LEG_B, length: 0.1999357395972641, volume: 0.2580044409426259, height: 0.2807017543859649}
- {id: 2, label: BODY, length: 0.08687816975284746, volume: 0.06711553613637992, height: 0.6083333333333334}
- {id: 3, label: UNLABELED, length: 0.011854954449841283, volume: 0.0032948929159802307,
  height: 0.5}
- {id: 4, label: LOWBODY, length: 0.05131330640332354, volume: 0.08122627318959962,
  height: 0.6015151515151514}
- {id: 5, label: HEAD, length: 0.1488958106675241, volume: 0.13996132082229068, height: 0.8994444444444446}
- {id: 6, label: LEG_A, length: 0.20260007981044684, volume: 0.2471169686985173, height: 0.28114035087719297}
- {id: 7, label: ARM_A, length: 0.14992705471267204, volume: 0.10192679607477975,
  height: 0.8080246913580247}
edges:
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
