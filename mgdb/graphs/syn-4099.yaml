id: syn-4099
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 510
nodes:
- {id: 0, label: ARM_B, length: 0.15689143055646315, volume: 0.09095780308104488,
  height: 0.7506520605112154}
- {id: 1, label: BODY, length: 0.019167514194291076, volume: 0.017012726054922975,
  height: 0.7957746478873239}
- {id: 2, label: LOWBODY, length: 0.12726768966813803, volume: 0.33382451440053584,
  height: 0.6408450704225354}
- {id: 3, label: HEAD, length: 0.08252813022781379, volume: 0.1144005358338915, height: 0.9145539906103288}
- {id: 4, label: LEG_B, length: 0.2251899248302737, volume: 0.19611520428667115, height: 0.26657506011679843}
- {id: 5, label: ARM_A, length: 0.17418759977441478, volume: 0.07809778968519758,
  height: 0.8957746478873243}
- {id: 6, label: LEG_A, length: 0.2147677107486056, volume: 0.1695914266577361, height: 0.2535211267605634}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
