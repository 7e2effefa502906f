id: syn-4622
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4425
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4425
nodes:
- {id: 0, label: LEG_B, length: 0.27922147799471836, volume: 0.1982346983070467, height: 0.25531914893617014}
- {id: 1, label: BODY, length: 0.08896227253111931, volume: 0.15395745912313705, height: 0.6956399437412095}
- {id: 2, label: LOWBODY, length: 0.026622276442934037, volume: 0.03791057734047171,
  height: 0.570464135021097}
- {id: 3, label: LEG_A, length: 0.27006803769699317, volume: 0.22948922008392417,
  height: 0.2547805009426339}
- {id: 4, label: ARM_B, length: 0.10417826737382617, volume: 0.10034727246418752,
  height: 0.5959915611814344}
- {id: 5, label: HEAD_UPARM, length: 0.10139510910884494, volume: 0.1885400086818116,
  height: 0.8924050632911391}
- {id: 6, label: ARM_A, length: 0.12955255885156414, volume: 0.09152076399942122,
  height: 0.6765822784810127}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [5, 6]
