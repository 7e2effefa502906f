id: syn-4189
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 540
nodes:
- {id: 0, label: LEG_A, length: 0.21654067698180315, volume: 0.2323204796293773, height: 0.41811965811965807}
- {id: 1, label: LEG_B, length: 0.25355086801845866, volume: 0.2548031066902848, height: 0.28750000000000003}
- {id: 2, label: LOWBODY, length: 0.06792774718388755, volume: 0.18244992505790977,
  height: 0.6866666666666666}
- {id: 3, label: ARM_A, length: 0.18704312389677236, volume: 0.0952445837307535, height: 0.7921568627450982}
- {id: 4, label: HEAD, length: 0.08578333899995848, volume: 0.12522141981196347, height: 0.9122222222222222}
- {id: 5, label: BODY, length: 0.01317840988265876, volume: 0.018803651723668074,
  height: 0.7896296296296295}
- {id: 6, label: ARM_B, length: 0.17597583503646103, volume: 0.09115683335604305,
  height: 0.8169444444444444}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
