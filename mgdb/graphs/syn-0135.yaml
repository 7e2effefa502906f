id: syn-0135
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.16515251684460253, volume: 0.10326259106746911,
  height: 0.6392156862745099}
- {id: 1, label: LEG_B, length: 0.23693462914908056, volume: 0.24627811213177064,
  height: 0.346003016591252}
- {id: 2, label: BODY, length: 0.08188051872017808, volume: 0.20034843205574915, height: 0.5830882352941177}
- {id: 3, label: HEAD, length: 0.07714840149691232, volume: 0.11086474501108647, height: 0.7756862745098041}
- {id: 4, label: LEG_A, length: 0.25345450436073486, volume: 0.24390243902439027,
  height: 0.2309462915601022}
- {id: 5, label: ARM_A, length: 0.18542942942849167, volume: 0.09534368070953438,
  height: 0.8411764705882353}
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
