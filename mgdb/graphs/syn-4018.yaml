id: syn-4018
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:990
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 990
nodes:
- {id: 0, label: LEG_B, length: 0.26461327102924703, volume: 0.25086597388755666,
  height: 0.3015771526001705}
- {id: 1, label: BODY, length: 0.08396711323230832, volume: 0.17346123101518787, height: 0.6995506535947713}
- {id: 2, label: LEG_A, length: 0.2189050113523094, volume: 0.26112443378630434, height: 0.3543417366946777}
- {id: 3, label: ARM_B, length: 0.15995619395504343, volume: 0.10551558752997603,
  height: 0.7585294117647059}
- {id: 4, label: HEAD, length: 0.0908217131062492, volume: 0.116839861444178, height: 0.9100678733031675}
- {id: 5, label: ARM_A, length: 0.18173669732484254, volume: 0.09219291233679724,
  height: 0.6696623093681918}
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
