id: syn-0404
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.15229450562884092, volume: 0.10740122426266001,
  height: 0.6359090909090909}
- {id: 1, label: LEG_B, length: 0.25429628471280247, volume: 0.24529771841958822,
  height: 0.22896518375241767}
- {id: 2, label: BODY, length: 0.07472820486932291, volume: 0.18642181413466893, height: 0.5632102272727273}
- {id: 3, label: HEAD, length: 0.0801699309379591, volume: 0.12120200333889818, height: 0.7549715909090908}
- {id: 4, label: LEG_A, length: 0.2579241020918933, volume: 0.23394546466332777, height: 0.22872340425531906}
- {id: 5, label: ARM_A, length: 0.1805869717591813, volume: 0.105731775180857, height: 0.82421875}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
