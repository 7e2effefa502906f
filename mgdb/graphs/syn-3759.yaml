id: syn-3759
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 300
nodes:
- {id: 0, label: ARM_B, length: 0.1329478418089863, volume: 0.09141981613891725, height: 0.5702923976608186}
- {id: 1, label: LOWBODY, length: 0.04194083627308921, volume: 0.07929009193054136,
  height: 0.5944444444444444}
- {id: 2, label: LEG_B, length: 0.27262174788582455, volume: 0.22280388151174665,
  height: 0.25659259259259254}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.12270000946983797, volume: 0.2309754851889683,
  height: 0.8600000000000002}
- {id: 4, label: BODY, length: 0.03424276487389496, volume: 0.037538304392236974,
  height: 0.6859259259259258}
- {id: 5, label: LEG_A, length: 0.27716989206758935, volume: 0.22944330949948924,
  height: 0.25540740740740736}
- {id: 6, label: ARM_A, length: 0.11837690762077763, volume: 0.10852911133810009,
  height: 0.6518518518518518}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
