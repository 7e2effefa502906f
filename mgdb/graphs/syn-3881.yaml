id: syn-3881
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1290
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1290
nodes:
- {id: 0, label: LEG_A, length: 0.2743803161937084, volume: 0.27343855389181165, height: 0.3479284369114878}
- {id: 1, label: LEG_B, length: 0.21763825393502773, volume: 0.2161068393363011, height: 0.4615505335844319}
- {id: 2, label: LOWBODY, length: 0.06719144965549152, volume: 0.14326183731282882,
  height: 0.7988700564971751}
- {id: 3, label: ARM_B, length: 0.15874181584509003, volume: 0.10791852151625524,
  height: 0.7992177314211211}
- {id: 4, label: BODY, length: 0.02281070138520965, volume: 0.034264130581411034,
  height: 0.8771186440677968}
- {id: 5, label: HEAD, length: 0.08496574727843603, volume: 0.13489815189531904, height: 0.9649717514124291}
- {id: 6, label: ARM_A, length: 0.17427171570703667, volume: 0.09011196546607311,
  height: 0.8681732580037668}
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
