id: syn-4590
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2715
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2715
nodes:
- {id: 0, label: ARM_A, length: 0.11309982388811725, volume: 0.08660537846894063,
  height: 0.7356418918918918}
- {id: 1, label: BODY_LEGS, length: 0.1825173554946472, volume: 0.3483976286622562,
  height: 0.5902569235902569}
- {id: 2, label: ARM_B, length: 0.05032547342622193, volume: 0.0902139359051465, height: 0.7950450450450451}
- {id: 3, label: LEG_B, length: 0.20991958974851194, volume: 0.13231377266088154,
  height: 0.19650900900900906}
- {id: 4, label: HEAD_UPARM, length: 0.08004590335891193, volume: 0.1439127072772575,
  height: 0.9253003003003003}
- {id: 5, label: ARM_A, length: 0.15806997460091737, volume: 0.07002319786923275,
  height: 0.8947583947583948}
- {id: 6, label: LEG_A, length: 0.20602187948267242, volume: 0.1285333791562849, height: 0.19735360360360366}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 6]
- [4, 5]
