# Valores de demonstração, fictícios, do roteiro clinica.yaml.
consulta_especialidade: "cardiologia"
consulta_data: "2026-12-18"
consulta_hora: "09:30"
consulta_medica: "Marina Souza"
