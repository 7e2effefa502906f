id: syn-2236
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1370290727112106, volume: 0.09667696481048903, height: 0.8331746031746031}
- {id: 1, label: LEG_B, length: 0.22110378342730466, volume: 0.23916811091854417,
  height: 0.2866666666666667}
- {id: 2, label: BODY, length: 0.08582983787800766, volume: 0.037902192751111445,
  height: 0.7408187134502925}
- {id: 3, label: LOWBODY, length: 0.06570718763853689, volume: 0.15025243011076783,
  height: 0.6681481481481483}
- {id: 4, label: HEAD, length: 0.1306016352347388, volume: 0.13925099841760227, height: 0.9231746031746031}
- {id: 5, label: LEG_A, length: 0.22269941039899097, volume: 0.23939416773415717,
  height: 0.27092198581560273}
- {id: 6, label: ARM_A, length: 0.1370290727112106, volume: 0.097355135257328, height: 0.8331746031746031}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
