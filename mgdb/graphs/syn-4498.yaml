id: syn-4498
topology: ARM+BODY_LEGS+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2355
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2355
nodes:
- {id: 0, label: LEG_A, length: 0.2055175413873616, volume: 0.07099964676792654, height: 0.12139820500708555}
- {id: 1, label: LEG_B, length: 0.12413344098933762, volume: 0.05704697986577181,
  height: 0.1643835616438356}
- {id: 2, label: BODY_LEGS, length: 0.18598428495672742, volume: 0.3689509007417874,
  height: 0.4796095103133366}
- {id: 3, label: LEG_A, length: 0.02935964876962308, volume: 0.010861886259272343,
  height: 0.03287671232876713}
- {id: 4, label: LOWARM_A, length: 0.0898549050943972, volume: 0.07311903920876017,
  height: 0.6515630488233229}
- {id: 5, label: BODY_UPARM, length: 0.07129027926928239, volume: 0.11347580360296715,
  height: 0.7525944375259445}
- {id: 6, label: HEAD_UPARM, length: 0.09218967815333311, volume: 0.17900035323207347,
  height: 0.9109589041095891}
- {id: 7, label: ARM_A, length: 0.20167022137993762, volume: 0.1265453903214412, height: 0.7625570776255708}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
