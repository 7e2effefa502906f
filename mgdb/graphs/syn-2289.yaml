id: syn-2289
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_C, length: 0.27378897367098837, volume: 0.20600858369098715,
  height: 0.7867132867132867}
- {id: 1, label: LOWBODY, length: 0.08095343566700115, volume: 0.05543027569651561,
  height: 0.6874643874643878}
- {id: 2, label: LOWBODY, length: 0.0463002376761307, volume: 0.06816032588928495,
  height: 0.6340811965811967}
- {id: 3, label: BODY, length: 0.042001788131226916, volume: 0.041754564632283414,
  height: 0.737713675213675}
- {id: 4, label: HEAD, length: 0.08081576055880196, volume: 0.15370626318469485, height: 0.9030448717948717}
- {id: 5, label: LEG_B, length: 0.2611938552214925, volume: 0.2667491088964865, height: 0.2824001395429967}
- {id: 6, label: LEG_A, length: 0.21494594907435832, volume: 0.20819087800974762,
  height: 0.46434997750787227}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
