id: syn-4615
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3165
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3165
nodes:
- {id: 0, label: LEG_B, length: 0.1839549074921659, volume: 0.23553719008264462, height: 0.48524046434494206}
- {id: 1, label: LEG_A, length: 0.26372282714490697, volume: 0.25552216378662657,
  height: 0.34399431414356785}
- {id: 2, label: LOWBODY, length: 0.05876416131608549, volume: 0.12854996243425995,
  height: 0.7750138197899392}
- {id: 3, label: BODY, length: 0.028644794283916336, volume: 0.04357625845229151,
  height: 0.8656716417910446}
- {id: 4, label: ARM_A, length: 0.18982110055963472, volume: 0.12592036063110443,
  height: 0.7691542288557215}
- {id: 5, label: ARM_B, length: 0.19413968263366785, volume: 0.08234410217881293,
  height: 0.844414292175486}
- {id: 6, label: HEAD, length: 0.08095252656962278, volume: 0.12854996243425995, height: 0.9572139303482584}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
