id: syn-4051
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1980
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1980
nodes:
- {id: 0, label: ARM_A, length: 0.1419339309775482, volume: 0.07203166226912928, height: 0.825313432835821}
- {id: 1, label: LOWBODY, length: 0.05322151881159882, volume: 0.017810026385224276,
  height: 0.7507462686567165}
- {id: 2, label: HEAD, length: 0.07246983922309064, volume: 0.11398416886543537, height: 0.8489092996555685}
- {id: 3, label: LOWBODY, length: 0.07695056901920938, volume: 0.18113456464379948,
  height: 0.6650912106135985}
- {id: 4, label: BODY, length: 0.04426220395207142, volume: 0.054221635883905016,
  height: 0.7774875621890549}
- {id: 5, label: LEG_B, length: 0.22046501702749682, volume: 0.25620052770448554,
  height: 0.31277821419219687}
- {id: 6, label: LEG_A, length: 0.2341223242812509, volume: 0.24274406332453827, height: 0.28476664297559817}
- {id: 7, label: ARM_A, length: 0.042781732472996804, volume: 0.020316622691292877,
  height: 0.7618159203980102}
- {id: 8, label: ARM_B, length: 0.11379286423473692, volume: 0.04155672823218998,
  height: 0.8733830845771142}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 7]
- [4, 8]
- [5, 6]
- [7, 8]
