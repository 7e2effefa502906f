id: syn-4254
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 720
nodes:
- {id: 0, label: ARM_B, length: 0.1547139790146627, volume: 0.098820815175596, height: 0.6041496041496042}
- {id: 1, label: LOWBODY, length: 0.06951180318047466, volume: 0.14906434247628814,
  height: 0.6563706563706563}
- {id: 2, label: HEAD, length: 0.08465596473961115, volume: 0.1233017175083312, height: 0.8905670376258609}
- {id: 3, label: BODY, length: 0.09384685267021499, volume: 0.0842091771340682, height: 0.6621621621621622}
- {id: 4, label: ARM_A, length: 0.1541619595968568, volume: 0.09048961804665472, height: 0.6652187902187903}
- {id: 5, label: LEG_B, length: 0.2107475452679282, volume: 0.23199179697513458, height: 0.2846627114919798}
- {id: 6, label: LEG_A, length: 0.23236189553025158, volume: 0.22212253268392723,
  height: 0.2753890253890254}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
