id: syn-4025
topology: ARM*2+BODY+BODY_UPARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1200
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1200
nodes:
- {id: 0, label: ARM_B, length: 0.19366562793105763, volume: 0.08226931683559299,
  height: 0.8610421836228286}
- {id: 1, label: HEAD, length: 0.08103982401274389, volume: 0.11609845991838884, height: 0.8451676528599608}
- {id: 2, label: BODY_UPARM, length: 0.06408304693131704, volume: 0.12741871791496642,
  height: 0.7371794871794872}
- {id: 3, label: BODY, length: 0.05854638498435738, volume: 0.10543635645649599, height: 0.6217948717948718}
- {id: 4, label: LEG_B, length: 0.2690500663859332, volume: 0.23733052520731868, height: 0.28790412486064665}
- {id: 5, label: ARM_A, length: 0.06208232133184493, volume: 0.08108463867316046,
  height: 0.6743589743589743}
- {id: 6, label: LEG_A, length: 0.2715327284227458, volume: 0.2503619849940766, height: 0.43706293706293714}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
