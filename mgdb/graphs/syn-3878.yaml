id: syn-3878
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1200
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1200
nodes:
- {id: 0, label: LEG_B, length: 0.26137409413985796, volume: 0.2600204237937197, height: 0.3582826747720365}
- {id: 1, label: LEG_A, length: 0.22276566500122247, volume: 0.22134286443706921,
  height: 0.4604247104247106}
- {id: 2, label: BODY, length: 0.07621668459961252, volume: 0.17819760020423797, height: 0.8124999999999999}
- {id: 3, label: ARM_B, length: 0.14983076708141807, volume: 0.11143732448302274,
  height: 0.7924107142857142}
- {id: 4, label: UNLABELED, length: 0.014609806810000365, volume: 0.00791422006637733,
  height: 0.9047619047619049}
- {id: 5, label: ARM_A, length: 0.19422523594322286, volume: 0.09229001787081952,
  height: 0.8080357142857143}
- {id: 6, label: HEAD, length: 0.0809777464246658, volume: 0.12879754914475364, height: 0.9630952380952383}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
