id: syn-2939
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arm_on_body_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.17606335886893743, volume: 0.09648338548651468,
  height: 0.7458219976680919}
- {id: 1, label: LOWBODY, length: 0.0722702501475965, volume: 0.14461332141260616,
  height: 0.6506024096385543}
- {id: 2, label: LEG_B, length: 0.2578564512138344, volume: 0.24549247504097751, height: 0.2673334848829279}
- {id: 3, label: BODY, length: 0.027537795998219726, volume: 0.03702875875428401,
  height: 0.7650602409638555}
- {id: 4, label: HEAD_UPARM, length: 0.08906036591801998, volume: 0.15891819400983462,
  height: 0.9029803424223208}
- {id: 5, label: ARM_A, length: 0.11935532663955763, volume: 0.08106094471762779,
  height: 0.714510214772132}
- {id: 6, label: LEG_A, length: 0.2578564512138345, volume: 0.23640292057815526, height: 0.26710616049102065}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 6]
- [3, 4]
- [3, 5]
