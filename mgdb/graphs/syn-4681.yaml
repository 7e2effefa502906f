id: syn-4681
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 105
nodes:
- {id: 0, label: LEG_B, length: 0.035377643231765836, volume: 0.02658655651520841,
  height: 0.44598765432098764}
- {id: 1, label: LEG_A, length: 0.19184958514779046, volume: 0.14329703342095382,
  height: 0.225161669606114}
- {id: 2, label: LEG_B, length: 0.033576028531330716, volume: 0.06331205407435223,
  height: 0.5061728395061729}
- {id: 3, label: ARM_B, length: 0.17219544365808576, volume: 0.09740893728877206,
  height: 0.8967452300785635}
- {id: 4, label: HEAD, length: 0.07785544146405135, volume: 0.12437101013894104, height: 0.8943758573388204}
- {id: 5, label: BODY, length: 0.08885047693277427, volume: 0.21922643634998124, height: 0.6549707602339184}
- {id: 6, label: LEG_A, length: 0.2232844175663123, volume: 0.2307172361997747, height: 0.2669135802469136}
- {id: 7, label: ARM_A, length: 0.17701096346788936, volume: 0.09508073601201653,
  height: 0.8960905349794238}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
