id: syn-3829
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2430
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2430
nodes:
- {id: 0, label: ARM_B, length: 0.1342888706128453, volume: 0.09450350012963443, height: 0.6296992481203006}
- {id: 1, label: LEG_B, length: 0.246027193592354, volume: 0.23723100855587242, height: 0.3092105263157895}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.10579114802735604, volume: 0.1813585688358828,
  height: 0.8815789473684209}
- {id: 3, label: BODY, length: 0.04168013791493974, volume: 0.05366865439460721, height: 0.7171052631578947}
- {id: 4, label: LOWBODY, length: 0.047018288012158245, volume: 0.10254083484573503,
  height: 0.6184210526315789}
- {id: 5, label: LEG_A, length: 0.27760340046219084, volume: 0.22750842623800882,
  height: 0.28289473684210525}
- {id: 6, label: ARM_A, length: 0.1475909613781559, volume: 0.10318900700025928, height: 0.7053775743707094}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
