id: syn-4113
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:930
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 930
nodes:
- {id: 0, label: ARM_B, length: 0.17977736482934564, volume: 0.09933035714285714,
  height: 0.7689144736842105}
- {id: 1, label: LEG_B, length: 0.20857487954560885, volume: 0.2440011160714286, height: 0.269110275689223}
- {id: 2, label: BODY, length: 0.08900679897125324, volume: 0.20633370535714288, height: 0.6192982456140351}
- {id: 3, label: HEAD, length: 0.09360839651107651, volume: 0.12290736607142858, height: 0.8545706371191134}
- {id: 4, label: LEG_A, length: 0.2252227102844425, volume: 0.2347935267857143, height: 0.2962213225371119}
- {id: 5, label: ARM_A, length: 0.18009415060034079, volume: 0.09207589285714286,
  height: 0.8286549707602339}
- {id: 6, label: UNLABELED, length: 0.02371569925793244, volume: 0.0005580357142857144,
  height: 0.9857456140350876}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [5, 6]
