id: syn-4142
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 300
nodes:
- {id: 0, label: ARM_B, length: 0.16845816721937604, volume: 0.10457063711911357,
  height: 0.7597313596491228}
- {id: 1, label: LOWBODY, length: 0.07978550893412646, volume: 0.19376731301939057,
  height: 0.6190058479532164}
- {id: 2, label: HEAD, length: 0.08447456378997785, volume: 0.12340720221606648, height: 0.8549707602339182}
- {id: 3, label: LEG_B, length: 0.2273662457608068, volume: 0.24265927977839333, height: 0.2631578947368421}
- {id: 4, label: BODY, length: 0.016568505013590244, volume: 0.024653739612188363,
  height: 0.7383040935672514}
- {id: 5, label: LEG_A, length: 0.25744263907120063, volume: 0.22645429362880884,
  height: 0.2649938800489595}
- {id: 6, label: ARM_A, length: 0.1659043702109221, volume: 0.08448753462603878, height: 0.8760558804418453}
edges:
- [0, 1]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
