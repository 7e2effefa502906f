id: syn-1110
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+kick_r+arms_forward+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: kick_r
  left_arm_pose: arms_forward
  right_arm_pose: walk_r
nodes:
- {id: 0, label: UNLABELED, length: 0.020598249188939405, volume: 0.0035063113604488078,
  height: 0.5270270270270271}
- {id: 1, label: ARM_B, length: 0.15101634792885524, volume: 0.10352384291725104,
  height: 0.7012012012012011}
- {id: 2, label: UNLABELED, length: 0.02128076939258545, volume: 0.0006136044880785412,
  height: 0.5337837837837838}
- {id: 3, label: LEG_B, length: 0.2298356273321725, volume: 0.23553646563814865, height: 0.4104104104104105}
- {id: 4, label: BODY, length: 0.06906404266760338, volume: 0.16427068723702662, height: 0.6682754182754183}
- {id: 5, label: UNLABELED, length: 0.01701772181440269, volume: 0.0069249649368863945,
  height: 0.7717717717717718}
- {id: 6, label: HEAD, length: 0.09077630214115495, volume: 0.133765778401122, height: 0.8980855855855856}
- {id: 7, label: LEG_A, length: 0.2516590825576867, volume: 0.2513148667601683, height: 0.27187187187187173}
- {id: 8, label: ARM_A, length: 0.14875185697659982, volume: 0.10054347826086955,
  height: 0.8336798336798338}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 8]
