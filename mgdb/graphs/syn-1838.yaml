id: syn-1838
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1939334139055833, volume: 0.09994121105232216, height: 0.8784271284271284}
- {id: 1, label: LEG_B, length: 0.25150619981976025, volume: 0.26033705663335294,
  height: 0.2643239113827349}
- {id: 2, label: BODY, length: 0.07086316793283186, volume: 0.17636684303350972, height: 0.6761904761904762}
- {id: 3, label: HEAD, length: 0.07830123928549934, volume: 0.12365275328238293, height: 0.8953399541634834}
- {id: 4, label: LEG_A, length: 0.21444410412173387, volume: 0.24093670389966684,
  height: 0.45306965761511214}
- {id: 5, label: ARM_A, length: 0.19095187493459156, volume: 0.09876543209876544,
  height: 0.8787878787878788}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
