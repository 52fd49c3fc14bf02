# Valores de demonstração, fictícios, do roteiro clinica.yaml: o que o sistema da clínica
# responde (sem host no kiosk.conf, o kiosk responde daqui; `rosto demo-host` também). As
# respostas de um serviço saem cada uma na sua vez. Formato: docs/host-api.md.
services:
  horarios:
    - { outcome: ok }
    - { outcome: sem_horarios }
  marcar:
    - { outcome: horario_ocupado }
    - { outcome: ok, values: { protocolo: "482913" }, delay_s: 1.2 }
  consulta:
    - outcome: ok
      values:
        consulta_especialidade: "cardiologia"
        consulta_data: "18/12/2026"
        consulta_hora: "9h30"
        consulta_medica: "Marina Souza"
    - { outcome: nao_encontrada }
  cancelar:
    - { outcome: ok }
