id: syn-3988
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 90
nodes:
- {id: 0, label: ARM_A, length: 0.19027034120737119, volume: 0.09392553886348791,
  height: 0.6551598173515982}
- {id: 1, label: HEAD_UPARM, length: 0.10132374321712287, volume: 0.16250816459830175,
  height: 0.8901423583131883}
- {id: 2, label: BODY_ARM, length: 0.11431734468286084, volume: 0.2563030698889614,
  height: 0.6643835616438356}
- {id: 3, label: LEG_A, length: 0.29296488337012694, volume: 0.2474199869366427, height: 0.2618975139523085}
- {id: 4, label: LEG_B, length: 0.3011236875225182, volume: 0.23984323971260613, height: 0.24727020051618015}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
