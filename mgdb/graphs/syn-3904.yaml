id: syn-3904
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2010
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2010
nodes:
- {id: 0, label: LEG_B, length: 0.21454027790975053, volume: 0.24759713009340734,
  height: 0.26923868312757204}
- {id: 1, label: LEG_A, length: 0.2295818284714041, volume: 0.23487207255990253, height: 0.22863431907359558}
- {id: 2, label: LOWBODY, length: 0.07538664744925554, volume: 0.2015703262488155,
  height: 0.5864197530864198}
- {id: 3, label: HEAD, length: 0.1198291977366112, volume: 0.12792744009746854, height: 0.8327160493827159}
- {id: 4, label: BODY, length: 0.01429838440872785, volume: 0.023284147827264113,
  height: 0.7023319615912209}
- {id: 5, label: ARM_A, length: 0.15321972261447933, volume: 0.06565588195478543,
  height: 0.8051146384479718}
- {id: 6, label: ARM_B, length: 0.16415683853262772, volume: 0.09476106673886557,
  height: 0.8098177542621988}
- {id: 7, label: UNLABELED, length: 0.028987102877143723, volume: 0.004331934479490998,
  height: 0.9691358024691359}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 7]
