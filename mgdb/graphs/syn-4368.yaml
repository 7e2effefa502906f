id: syn-4368
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 660
nodes:
- {id: 0, label: LOWBODY, length: 0.05354686360890859, volume: 0.03679709769370303,
  height: 0.7413019079685744}
- {id: 1, label: LEG_A, length: 0.1865829026837485, volume: 0.14576315107540813, height: 0.19070561075981127}
- {id: 2, label: BODY_LEGS, length: 0.12714724586556084, volume: 0.3634361233480176,
  height: 0.5986862931307375}
- {id: 3, label: LEG_B, length: 0.19281159834141876, volume: 0.15133454262762372,
  height: 0.2113224335446557}
- {id: 4, label: ARM_A, length: 0.16750331072743296, volume: 0.07877688520342058,
  height: 0.8610425240054869}
- {id: 5, label: BODY, length: 0.02017748746821837, volume: 0.013863695257838817,
  height: 0.7834362139917694}
- {id: 6, label: HEAD, length: 0.0674768543405839, volume: 0.10883648613630474, height: 0.8944738389182831}
- {id: 7, label: ARM_B, length: 0.1847537369641282, volume: 0.10119201865768333, height: 0.8723674655047202}
edges:
- [0, 2]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
