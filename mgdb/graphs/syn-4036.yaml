id: syn-4036
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1350
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1350
nodes:
- {id: 0, label: LEG_B, length: 0.1562702372482215, volume: 0.11392247289043998, height: 0.3038049940546968}
- {id: 1, label: ARM_B, length: 0.15962800702795688, volume: 0.08238813411442104,
  height: 0.8335385878489328}
- {id: 2, label: LEG_A, length: 0.03388909314659811, volume: 0.05185092858033155,
  height: 0.40558292282430214}
- {id: 3, label: LOWBODY, length: 0.10615787077453724, volume: 0.2753334164277702,
  height: 0.5341802782819117}
- {id: 4, label: LEG_B, length: 0.04707725730557897, volume: 0.019818023183347876,
  height: 0.4806034482758621}
- {id: 5, label: HEAD, length: 0.05696619766190586, volume: 0.09996260750342764, height: 0.818390804597701}
- {id: 6, label: BODY, length: 0.023556210119869418, volume: 0.036395363330425035,
  height: 0.7183908045977011}
- {id: 7, label: LEG_A, length: 0.23797607415788702, volume: 0.21949395487972082,
  height: 0.21600784973366974}
- {id: 8, label: ARM_A, length: 0.1784790525574449, volume: 0.10083509909011593, height: 0.6471264367816092}
edges:
- [0, 2]
- [0, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 7]
- [3, 6]
- [3, 7]
- [3, 8]
- [5, 6]
- [6, 8]
