id: syn-4084
topology: ARM+BODY+HEAD+LEG*2/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_A, length: 0.07118558460072431, volume: 0.0868860633258539, height: 0.7555321390937829}
- {id: 1, label: LEG_A, length: 0.08814487586000162, volume: 0.10845175766641735,
  height: 0.5996347031963472}
- {id: 2, label: LOWBODY, length: 0.04183337825328136, volume: 0.02916978309648467,
  height: 0.6883561643835616}
- {id: 3, label: LOWBODY, length: 0.055966610019438943, volume: 0.09162303664921466,
  height: 0.6213698630136987}
- {id: 4, label: LOWBODY, length: 0.03829818638116815, volume: 0.06507105459985041,
  height: 0.732876712328767}
- {id: 5, label: BODY, length: 0.01810485005303992, volume: 0.019197207678883072,
  height: 0.8013698630136986}
- {id: 6, label: LEG_B, length: 0.22360233958347836, volume: 0.17140363999002742,
  height: 0.24911460073504846}
- {id: 7, label: HEAD, length: 0.06743750274302164, volume: 0.11106955871353777, height: 0.9109589041095891}
- {id: 8, label: LEG_A, length: 0.2246763972312758, volume: 0.1613064073797058, height: 0.26013698630136983}
- {id: 9, label: LEG_B, length: 0.17075027527456982, volume: 0.15582149090002492,
  height: 0.6897716894977169}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 6]
- [1, 8]
- [1, 9]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [3, 8]
- [3, 9]
- [4, 5]
- [5, 7]
- [5, 9]
- [6, 8]
- [6, 9]
- [7, 9]
- [8, 9]
