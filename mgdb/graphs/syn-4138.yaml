id: syn-4138
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_B, length: 0.2017718280618345, volume: 0.09323784602671807, height: 0.773061224489796}
- {id: 1, label: BODY, length: 0.08570984908501392, volume: 0.21291833080842856, height: 0.6508928571428572}
- {id: 2, label: HEAD, length: 0.07729028515011961, volume: 0.12036909516595509, height: 0.8919642857142857}
- {id: 3, label: LEG_B, length: 0.23929445131118815, volume: 0.24858834871229857,
  height: 0.25357142857142856}
- {id: 4, label: ARM_A, length: 0.1781724231543369, volume: 0.0999862277923151, height: 0.883809523809524}
- {id: 5, label: LEG_A, length: 0.21776116323750697, volume: 0.22490015149428452,
  height: 0.29575289575289565}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
