id: syn-4362
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 480
nodes:
- {id: 0, label: LEG_A, length: 0.2158384862206163, volume: 0.18761601697162558, height: 0.20448099829835503}
- {id: 1, label: LEG_B, length: 0.23276163075288148, volume: 0.1748872977989923, height: 0.2002268859897901}
- {id: 2, label: LOWBODY, length: 0.1145648683357286, volume: 0.3109254839565102,
  height: 0.552677942212826}
- {id: 3, label: ARM_A, length: 0.17831510707600817, volume: 0.10832670379209759,
  height: 0.8058005880780541}
- {id: 4, label: BODY, length: 0.025643601983340213, volume: 0.03659506762132061,
  height: 0.7044573643410853}
- {id: 5, label: ARM_B, length: 0.15633400204129594, volume: 0.07372049854150092,
  height: 0.8629994036970782}
- {id: 6, label: HEAD, length: 0.07654230359012916, volume: 0.10792893131795281, height: 0.8136950904392763}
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
