id: syn-4463
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 555
nodes:
- {id: 0, label: ARM_B, length: 0.13104592133183818, volume: 0.09420352828712955,
  height: 0.7064327485380117}
- {id: 1, label: HEAD, length: 0.12255639507762882, volume: 0.1685930303293647, height: 0.8743055555555557}
- {id: 2, label: LEG_B, length: 0.26113186813450084, volume: 0.2485443642999913, height: 0.28468468468468466}
- {id: 3, label: BODY, length: 0.022444877152726726, volume: 0.014426001564265227,
  height: 0.7185185185185184}
- {id: 4, label: LOWBODY, length: 0.0521428503012914, volume: 0.11019379508125487,
  height: 0.6416666666666667}
- {id: 5, label: LEG_A, length: 0.27630476799969295, volume: 0.25123837664030585,
  height: 0.26965811965811964}
- {id: 6, label: ARM_A, length: 0.13437332000232097, volume: 0.11280090379768834,
  height: 0.7092592592592594}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
