id: syn-2692
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17910971385627114, volume: 0.10479041916167667,
  height: 0.7620535714285713}
- {id: 1, label: LEG_B, length: 0.2417342458938857, volume: 0.2638860210613257, height: 0.24558423913043476}
- {id: 2, label: BODY, length: 0.07026157275613178, volume: 0.16828412141234775, height: 0.6025390625}
- {id: 3, label: HEAD, length: 0.0788811942903292, volume: 0.1109849266983275, height: 0.874080882352941}
- {id: 4, label: LEG_A, length: 0.25090355934711106, volume: 0.2507743134420814, height: 0.24524456521739127}
- {id: 5, label: ARM_A, length: 0.17910971385627109, volume: 0.10128019822424118,
  height: 0.7620535714285713}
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
