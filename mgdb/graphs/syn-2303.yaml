id: syn-2303
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.19209366999764604, volume: 0.1661147072105976, height: 0.7293447293447293}
- {id: 1, label: LEG_B, length: 0.2171294816932901, volume: 0.18500677404786994, height: 0.39195704580319957}
- {id: 2, label: LOWBODY, length: 0.019536853824090764, volume: 0.0176877916603944,
  height: 0.5603632478632479}
- {id: 3, label: BODY, length: 0.06708060217088245, volume: 0.1258467559837423, height: 0.667094017094017}
- {id: 4, label: HEAD, length: 0.08561010908891788, volume: 0.12592202318229714, height: 0.8903133903133903}
- {id: 5, label: ARM_A, length: 0.19709569277272826, volume: 0.16754478398314016,
  height: 0.7268099547511312}
- {id: 6, label: LEG_A, length: 0.22145359045244448, volume: 0.21187716393195846,
  height: 0.27018548827059463}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
