# Valores de demonstração, fictícios, do roteiro banco.yaml: o que o sistema do banco responde a
# cada consulta (sem host no kiosk.conf, o kiosk responde daqui; `rosto demo-host` também). As
# respostas de um serviço saem cada uma na sua vez; `when` escolhe pela conta digitada.
# Formato: docs/host-api.md.
services:
  saldo:
    - { outcome: ok, values: { saldo: "1.234,56" } }
    - { outcome: conta_nao_encontrada }
    - { outcome: ok, values: { saldo: "87,40" }, delay_s: 1.5 }
    - { outcome: error }
  extrato:
    - outcome: ok
      delay_s: 1.2
      lists:
        lancamentos:
          - { data: "01/12/2026", descricao: "supermercado", valor: "87,40" }
          - { data: "11/12/2026", descricao: "farmácia", valor: "32,15" }
          - { data: "12/12/2026", descricao: "transferência recebida", valor: "500" }
          - { data: "14/12/2026", descricao: "padaria", valor: "12,90" }
          - { data: "15/12/2026", descricao: "conta de luz", valor: "148,33" }
    - { outcome: sem_lancamentos }
  saque:
    - { outcome: ok, delay_s: 1 }
    - { outcome: saldo_insuficiente }
  notas_retiradas:
    - { outcome: ok, delay_s: 4 }
    - { outcome: notas_recolhidas, delay_s: 6 }
  cartao:
    - { outcome: ok }
    - { outcome: nao_encontrado }
