id: syn-4416
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2100
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2100
nodes:
- {id: 0, label: LEG_B, length: 0.20469407012209379, volume: 0.16385200464096944,
  height: 0.19824890556597877}
- {id: 1, label: BODY_LEGS, length: 0.1411606358075584, volume: 0.3777233466546345,
  height: 0.5859304426377596}
- {id: 2, label: LEG_A, length: 0.18612295711653293, volume: 0.15083150702591208,
  height: 0.19699812382739207}
- {id: 3, label: ARM_A, length: 0.17947600629888782, volume: 0.09153023075931416,
  height: 0.8802565180824222}
- {id: 4, label: LOWBODY, length: 0.03973171724053489, volume: 0.04821451592110351,
  height: 0.7654132791327913}
- {id: 5, label: BODY, length: 0.05110351427135599, volume: 0.04344463065618151, height: 0.8210365853658539}
- {id: 6, label: LOWBODY, length: 0.03950069134716498, volume: 0.022173520690988782,
  height: 0.8281068524970963}
- {id: 7, label: ARM_B, length: 0.1279952729514866, volume: 0.04653861028748227, height: 0.6587301587301589}
- {id: 8, label: HEAD, length: 0.030215134844384577, volume: 0.05569163336341369,
  height: 0.9024390243902438}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
