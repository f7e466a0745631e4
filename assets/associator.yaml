# odam's default associator (tools/python/train/train_associator.py): narrower than released
descriptor_dim: 128
keypoint_encoder: [128]
GNN_layers: ['self', 'cross', 'self', 'cross', 'self', 'cross', 'self', 'cross']
self_GNN_layers: ['self', 'self']
sinkhorn_iterations: 100
match_threshold: 0.1
