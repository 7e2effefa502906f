id: syn-0513
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19788437340800805, volume: 0.1, height: 0.6536502546689305}
- {id: 1, label: LEG_B, length: 0.2191851932728084, volume: 0.2580477673935618, height: 0.2534113060428851}
- {id: 2, label: BODY, length: 0.07646523352505973, volume: 0.1771547248182762, height: 0.5976608187134503}
- {id: 3, label: LEG_A, length: 0.22515429847957705, volume: 0.2632398753894081, height: 0.2640812557710065}
- {id: 4, label: HEAD, length: 0.08342652790653872, volume: 0.10612668743509865, height: 0.8760233918128657}
- {id: 5, label: ARM_A, length: 0.19788437340800807, volume: 0.09543094496365524,
  height: 0.6536502546689305}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
