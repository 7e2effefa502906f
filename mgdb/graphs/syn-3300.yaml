id: syn-3300
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1885046634620523, volume: 0.11501997495677063, height: 0.6138510959939532}
- {id: 1, label: LEG_B, length: 0.24323550007793687, volume: 0.2457814083835192, height: 0.22660762418174815}
- {id: 2, label: LOWBODY, length: 0.06858556707652293, volume: 0.17083060044123785,
  height: 0.561624649859944}
- {id: 3, label: BODY, length: 0.019689213644478665, volume: 0.028918967264921592,
  height: 0.6675170068027211}
- {id: 4, label: LEG_A, length: 0.24285838993737693, volume: 0.23624113052292647,
  height: 0.22660762418174815}
- {id: 5, label: HEAD, length: 0.08005766842344826, volume: 0.1216981694591855, height: 0.7653061224489796}
- {id: 6, label: ARM_A, length: 0.15706899737818414, volume: 0.0815097489714388, height: 0.8418367346938775}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
