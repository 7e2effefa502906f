id: syn-3391
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 0
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2208087773914759, volume: 0.22574573661096217, height: 0.2598639455782313}
- {id: 1, label: LOWBODY, length: 0.07866043763826161, volume: 0.19568813095305992,
  height: 0.6465974625144176}
- {id: 2, label: ARM_B, length: 0.17308253979821808, volume: 0.12388068214224604,
  height: 0.7012477718360072}
- {id: 3, label: LEG_A, length: 0.23343636883946894, volume: 0.2208977356983973, height: 0.2567843137254902}
- {id: 4, label: BODY, length: 0.04489029114657913, volume: 0.06889864826327498, height: 0.7891067538126362}
- {id: 5, label: HEAD, length: 0.04640870113023574, volume: 0.10169394855415502, height: 0.899607843137255}
- {id: 6, label: ARM_A, length: 0.15724051638565578, volume: 0.06199737637597672,
  height: 0.9462418300653594}
- {id: 7, label: UNLABELED, length: 0.020976895765092585, volume: 0.00051331774368334,
  height: 0.981764705882353}
- {id: 8, label: UNLABELED, length: 0.0244954719050122, volume: 0.0006844236582444533,
  height: 0.9926470588235294}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
