id: syn-4504
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 555
nodes:
- {id: 0, label: LEG_A, length: 0.23644910508974773, volume: 0.26295964125560534,
  height: 0.29625199362041466}
- {id: 1, label: LEG_B, length: 0.23729392990867842, volume: 0.21004484304932733,
  height: 0.2731157731157731}
- {id: 2, label: LOWBODY, length: 0.09889575709268254, volume: 0.20089686098654705,
  height: 0.6601731601731603}
- {id: 3, label: ARM_B, length: 0.14470737588901392, volume: 0.10475336322869953,
  height: 0.725206611570248}
- {id: 4, label: LOWBODY, length: 0.020439140423097232, volume: 0.012017937219730941,
  height: 0.7996632996632997}
- {id: 5, label: ARM_A, length: 0.1414370722266975, volume: 0.08215246636771299, height: 0.6507177033492824}
- {id: 6, label: HEAD, length: 0.07408531717516781, volume: 0.10663677130044841, height: 0.915824915824916}
- {id: 7, label: BODY, length: 0.046692302194914916, volume: 0.020538116591928248,
  height: 0.835858585858586}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
