id: syn-4203
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 750
nodes:
- {id: 0, label: ARM_A, length: 0.1878541585441724, volume: 0.09103132983729999, height: 0.842296511627907}
- {id: 1, label: BODY, length: 0.12388579005180532, volume: 0.3423423423423424, height: 0.5755813953488372}
- {id: 2, label: UNLABELED, length: 0.017121946891907918, volume: 0.008471157724889069,
  height: 0.7222222222222222}
- {id: 3, label: HEAD, length: 0.0727457077450286, volume: 0.10985612478149792, height: 0.8192137320044297}
- {id: 4, label: LEG_A, length: 0.19538908718052286, volume: 0.17466720451795079,
  height: 0.25444596443228445}
- {id: 5, label: ARM_B, length: 0.19222578866362203, volume: 0.08699744520640043,
  height: 0.7774737802097583}
- {id: 6, label: LEG_B, length: 0.2107775209229408, volume: 0.18663439558961947, height: 0.22093023255813954}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
